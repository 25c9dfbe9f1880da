#include "wheelchair_nav/sensors/tum_rgbd_writer.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "wheelchair_nav/common/atomic_file.hpp"
#include "wheelchair_nav/sensors/depth_decoding.hpp"
#include "wheelchair_nav/sensors/tum_rgbd_sequence.hpp"

namespace wheelchair_nav {

TumRgbdWriter::TumRgbdWriter(const std::string& directory) : directory_(directory) {
  std::error_code error;
  std::filesystem::create_directories(directory_ + "/depth", error);
  if (error) throw std::runtime_error("TumRgbdWriter: cannot create " + directory_ + "/depth: " + error.message());
  depth_list_.open(directory_ + "/depth.txt", std::ios::trunc);
  ground_truth_.open(directory_ + "/groundtruth.txt", std::ios::trunc);
  if (!depth_list_ || !ground_truth_) throw std::runtime_error("TumRgbdWriter: cannot write the lists in " + directory_);
  depth_list_ << "# depth maps\n# written by wheelchair_nav\n# timestamp filename\n";
  ground_truth_ << "# ground truth trajectory\n# written by wheelchair_nav\n# timestamp tx ty tz qx qy qz qw\n";
}

void TumRgbdWriter::addFrame(double stamp, const DepthImage& depth, const Eigen::Isometry3d& T_world_camera) {
  if (depth.width < 1 || depth.height < 1) throw std::invalid_argument("TumRgbdWriter::addFrame: empty depth image");
  if (!std::isfinite(stamp) || (frames_ > 0 && !(stamp > last_stamp_)))
    throw std::invalid_argument("TumRgbdWriter::addFrame: stamps must be finite and increase");
  if (!T_world_camera.matrix().allFinite()) throw std::invalid_argument("TumRgbdWriter::addFrame: non-finite pose");

  const DepthMetres metres(depth);  // std::invalid_argument for an inconsistent image
  cv::Mat image(depth.height, depth.width, CV_16UC1);
  for (int v = 0; v < depth.height; ++v) {
    uint16_t* row = image.ptr<uint16_t>(v);
    for (int u = 0; u < depth.width; ++u) {
      const float z = metres[static_cast<size_t>(v) * depth.width + u];
      const double value = std::isnan(z) ? 0.0 : std::round(z * kTumDepthUnitsPerMetre);
      row[u] = value <= 65535.0 ? static_cast<uint16_t>(value) : 0;  // beyond 13.1 m: no return
    }
  }
  char name[64];
  std::snprintf(name, sizeof(name), "depth/%.6f.png", stamp);
  const std::string path = directory_ + "/" + name;
  // Encoded in memory, then saved atomically (imwrite may miss a full disk) before it is listed.
  std::vector<uchar> png;
  if (!cv::imencode(".png", image, png)) throw std::runtime_error("TumRgbdWriter: cannot encode " + path);
  try {
    writeFileAtomically(path, std::string(png.begin(), png.end()));
  } catch (const FileSaveError& e) {
    throw std::runtime_error(std::string("TumRgbdWriter: ") + e.what());
  }

  const Eigen::Quaterniond q(T_world_camera.linear());
  const Eigen::Vector3d t = T_world_camera.translation();
  char line[256];
  std::snprintf(line, sizeof(line), "%.6f %s\n", stamp, name);
  depth_list_ << line;
  std::snprintf(line, sizeof(line), "%.6f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", stamp, t.x(), t.y(), t.z(), q.x(),
                q.y(), q.z(), q.w());
  ground_truth_ << line;
  depth_list_.flush();
  ground_truth_.flush();
  if (!depth_list_ || !ground_truth_) throw std::runtime_error("TumRgbdWriter: cannot append to the lists in " + directory_);
  last_stamp_ = stamp;
  ++frames_;
}

}  // namespace wheelchair_nav
