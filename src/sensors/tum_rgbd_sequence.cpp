#include "wheelchair_nav/sensors/tum_rgbd_sequence.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "wheelchair_nav/sensors/depth_decoding.hpp"

namespace wheelchair_nav {

namespace {

struct StampedPose {
  double stamp;
  Eigen::Vector3d translation;
  Eigen::Quaterniond rotation;
};

[[noreturn]] void fail(const std::string& path, int line, const std::string& why) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + why);
}

/// Calls handle(fields, line_number) for every non-blank, non-comment line.
template <typename Handle>
void forEachRecord(const std::string& path, Handle handle) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    const size_t first = text.find_first_not_of(" \t\r");
    if (first == std::string::npos || text[first] == '#') continue;
    std::istringstream fields(text);
    std::vector<std::string> tokens;
    for (std::string token; fields >> token;) tokens.push_back(token);
    handle(tokens, line);
  }
}

double parseNumber(const std::string& token, const std::string& path, int line) {
  char* end = nullptr;
  const double value = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0' || !std::isfinite(value)) fail(path, line, "not a number: '" + token + "'");
  return value;
}

std::vector<StampedPose> readGroundTruth(const std::string& path) {
  std::vector<StampedPose> poses;
  forEachRecord(path, [&](const std::vector<std::string>& tokens, int line) {
    if (tokens.size() != 8) fail(path, line, "expected 'timestamp tx ty tz qx qy qz qw', got " + std::to_string(tokens.size()) + " fields");
    double v[8];
    for (int i = 0; i < 8; ++i) v[i] = parseNumber(tokens[i], path, line);
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (!(q.norm() > 1e-9)) fail(path, line, "zero quaternion");
    q.normalize();
    poses.push_back(StampedPose{v[0], Eigen::Vector3d(v[1], v[2], v[3]), q});
  });
  std::stable_sort(poses.begin(), poses.end(), [](const StampedPose& a, const StampedPose& b) { return a.stamp < b.stamp; });
  return poses;
}

/// Ground truth at `stamp` from the poses around it; false when none is close enough.
bool interpolate(const std::vector<StampedPose>& poses, double stamp, double max_gap, Eigen::Isometry3d& pose) {
  const auto after = std::lower_bound(poses.begin(), poses.end(), stamp,
                                      [](const StampedPose& p, double t) { return p.stamp < t; });
  if (after == poses.end()) return false;
  if (after->stamp == stamp) {
    pose = Eigen::Isometry3d::Identity();
    pose.linear() = after->rotation.toRotationMatrix();
    pose.translation() = after->translation;
    return true;
  }
  if (after == poses.begin()) return false;
  const StampedPose& before = *(after - 1);
  const double gap = after->stamp - before.stamp;
  if (!(gap > 0.0 && gap <= max_gap)) return false;
  const double f = (stamp - before.stamp) / gap;
  pose = Eigen::Isometry3d::Identity();
  pose.linear() = before.rotation.slerp(f, after->rotation).toRotationMatrix();
  pose.translation() = (1.0 - f) * before.translation + f * after->translation;
  return true;
}

}  // namespace

TumRgbdSequence::TumRgbdSequence(const std::string& directory, double max_ground_truth_gap) : directory_(directory) {
  const std::string depth_list = directory_ + "/depth.txt";
  forEachRecord(depth_list, [&](const std::vector<std::string>& tokens, int line) {
    if (tokens.size() != 2) fail(depth_list, line, "expected 'timestamp filename', got " + std::to_string(tokens.size()) + " fields");
    TumRgbdFrame frame;
    frame.stamp = parseNumber(tokens[0], depth_list, line);
    frame.depth_path = tokens[1].front() == '/' ? tokens[1] : directory_ + "/" + tokens[1];
    frames_.push_back(frame);
  });
  const std::string ground_truth_path = directory_ + "/groundtruth.txt";
  if (!std::ifstream(ground_truth_path)) return;  // a sequence without ground truth is fine
  const std::vector<StampedPose> poses = readGroundTruth(ground_truth_path);
  for (TumRgbdFrame& frame : frames_)
    frame.has_ground_truth = interpolate(poses, frame.stamp, max_ground_truth_gap, frame.T_world_camera);
}

DepthImage TumRgbdSequence::loadDepth(size_t i) const {
  const std::string& path = frames_.at(i).depth_path;
  // Checked first: OpenCV would also print a warning of its own.
  if (!std::ifstream(path)) throw std::runtime_error("cannot read depth image " + path);
  const cv::Mat image = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (image.empty()) throw std::runtime_error("cannot read depth image " + path);
  if (image.type() != CV_16UC1) throw std::runtime_error(path + ": not a single-channel 16-bit image");
  DepthImage depth;
  const std::string problem = decodeDepthImage(image.data, image.step[0] * image.rows, image.step[0], image.cols, image.rows,
                                               DepthPixelType::kUnsigned16, depth, kTumDepthUnitsPerMetre);
  if (!problem.empty()) throw std::runtime_error(path + ": " + problem);
  return depth;
}

}  // namespace wheelchair_nav
