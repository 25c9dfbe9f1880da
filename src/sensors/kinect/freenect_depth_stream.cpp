#include "wheelchair_nav/sensors/kinect/freenect_depth_stream.hpp"

#include <libfreenect.h>
#include <sys/time.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace wheelchair_nav {

FreenectDepthStream::FreenectDepthStream(int index, KinectDepthFormat format, FrameCallback on_frame)
    : on_frame_(std::move(on_frame)) {
  if (freenect_init(&context_, nullptr) < 0) {
    context_ = nullptr;
    throw std::runtime_error("libfreenect could not start (libusb failed to initialise)");
  }
  freenect_set_log_level(context_, FREENECT_LOG_ERROR);
  freenect_select_subdevices(context_, FREENECT_DEVICE_CAMERA);
  const int count = freenect_num_devices(context_);
  if (count <= index) {
    close();
    throw std::runtime_error("no Kinect at device index " + std::to_string(index) + " (" +
                             std::to_string(std::max(count, 0)) + " found: plugged in, powered?)");
  }
  if (freenect_open_device(context_, &device_, index) < 0) {
    device_ = nullptr;
    close();
    throw std::runtime_error("Kinect " + std::to_string(index) +
                             " found but not opened (USB permissions: the udev rule of libfreenect0.5, or in use)");
  }
  const freenect_frame_mode mode = freenect_find_depth_mode(
      FREENECT_RESOLUTION_MEDIUM, format == KinectDepthFormat::kRaw11Bit ? FREENECT_DEPTH_11BIT : FREENECT_DEPTH_MM);
  if (!mode.is_valid || freenect_set_depth_mode(device_, mode) < 0) {
    close();
    throw std::runtime_error("Kinect " + std::to_string(index) + " refused the 640 x 480 depth mode");
  }
  width_ = mode.width;
  height_ = mode.height;
  freenect_set_user(device_, this);
  freenect_set_depth_callback(device_, &FreenectDepthStream::onDepth);
  if (freenect_start_depth(device_) < 0) {
    close();
    throw std::runtime_error("Kinect " + std::to_string(index) + " did not start its depth stream");
  }
  started_ = true;
}

FreenectDepthStream::~FreenectDepthStream() { close(); }

void FreenectDepthStream::close() {
  if (device_) {
    if (started_) freenect_stop_depth(device_);
    freenect_close_device(device_);
    device_ = nullptr;
  }
  started_ = false;
  if (context_) {
    freenect_shutdown(context_);
    context_ = nullptr;
  }
}

bool FreenectDepthStream::processEvents(double timeout_s) {
  if (!context_) return false;
  timeval timeout;
  timeout.tv_sec = static_cast<time_t>(timeout_s);
  timeout.tv_usec = static_cast<suseconds_t>(1e6 * (timeout_s - std::floor(timeout_s)));
  return freenect_process_events_timeout(context_, &timeout) >= 0;
}

void FreenectDepthStream::onDepth(_freenect_device* device, void* data, uint32_t timestamp) {
  auto* self = static_cast<FreenectDepthStream*>(freenect_get_user(device));
  if (!self || !data || !self->on_frame_) return;
  self->on_frame_(static_cast<const uint16_t*>(data), static_cast<size_t>(self->width_) * self->height_, timestamp);
}

}  // namespace wheelchair_nav
