#pragma once
// Writes a recording that libfreenect's fakenect replays through the libfreenect API
// (FAKENECT_PATH=<directory>, the fakenect libfreenect.so first on the library path): one file
// per depth frame, "d-<time>-<device timestamp>.pgm", a one-line PGM header ("P5 640 480
// 65535\n") then the 11-bit raw pixels as uint16 in host byte order (what fakenect copies
// into the FREENECT_DEPTH_11BIT buffer, as fakenect-record writes them), and INDEX.txt listing
// the files in replay order. fakenect sleeps between frames as the <time> fields differ.
// Debian 12's fakenect (libfreenect 0.5.3) replays the 11-bit format only.
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace wheelchair_nav {

class FakenectDumpWriter {
 public:
  /// Creates `directory` (and its parents) and an empty INDEX.txt in it, replacing one there.
  /// Throws std::runtime_error when it cannot.
  explicit FakenectDumpWriter(std::string directory);

  /// Appends one depth frame: `raw` holds width * height 11-bit values (kKinectRawNoValue =
  /// no data); `time_s` is the recording time (> the previous frame's), `device_timestamp`
  /// what the depth callback will be given. Throws std::invalid_argument for a wrong size,
  /// std::runtime_error when a file cannot be written.
  void addDepth(double time_s, uint32_t device_timestamp, const std::vector<uint16_t>& raw, int width = 640,
                int height = 480);

  size_t frames() const { return frames_; }
  const std::string& directory() const { return directory_; }

 private:
  std::string directory_;
  std::ofstream index_;
  size_t frames_ = 0;
  double last_time_ = 0.0;
};

}  // namespace wheelchair_nav
