#pragma once
// One Kinect v1's depth stream through libfreenect: its own context (no process-wide state,
// so two drivers in one manager do not share one), the camera subdevice only (no motor or
// audio), 640 x 480 in the requested format. Uses only calls that Debian's fakenect also
// provides, so the same code replays a recording.
#include <cstddef>
#include <cstdint>
#include <functional>

#include "wheelchair_nav/sensors/kinect_depth.hpp"

struct _freenect_context;
struct _freenect_device;

namespace wheelchair_nav {

class FreenectDepthStream {
 public:
  /// Called on the thread that runs processEvents(), with width * height pixels.
  using FrameCallback = std::function<void(const uint16_t* pixels, size_t count, uint32_t device_timestamp)>;

  /// Opens device `index` and starts its depth stream; throws std::runtime_error saying why
  /// not (no such device, USB permissions, mode refused).
  FreenectDepthStream(int index, KinectDepthFormat format, FrameCallback on_frame);
  ~FreenectDepthStream();
  FreenectDepthStream(const FreenectDepthStream&) = delete;
  FreenectDepthStream& operator=(const FreenectDepthStream&) = delete;

  /// Handles USB events for up to `timeout_s` (frames arrive in the callback); false when
  /// libfreenect reports an error (the device is gone: close and reopen).
  bool processEvents(double timeout_s);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  static void onDepth(_freenect_device* device, void* data, uint32_t timestamp);
  void close();

  _freenect_context* context_ = nullptr;
  _freenect_device* device_ = nullptr;
  bool started_ = false;
  int width_ = 0, height_ = 0;
  FrameCallback on_frame_;
};

}  // namespace wheelchair_nav
