#include "wheelchair_nav/evaluation/square_loop_path.hpp"

#include <algorithm>
#include <cmath>

namespace wheelchair_nav {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kSquareSide = 2.0;  // m
}  // namespace

Pose2D clockwiseSquareLoopPose(double t, double side, double linear_speed, double angular_speed) {
  const double drive = side / linear_speed;
  const double turn = 0.5 * kPi / angular_speed;
  Pose2D pose;
  while (t > 0.0) {
    const double d = std::min(t, drive);
    pose = pose * Pose2D{linear_speed * d, 0.0, 0.0};
    t -= d;
    if (t <= 0.0) break;
    const double r = std::min(t, turn);
    pose = pose * Pose2D{0.0, 0.0, -angular_speed * r};
    t -= r;
  }
  return pose;
}

std::vector<Pose2D> bothSquareLoopsKeyframes() {
  std::vector<Pose2D> keys;
  for (double turn : {-1.0, 1.0}) {  // -1: clockwise (right turns), +1: counter-clockwise
    Pose2D pose;
    keys.push_back(pose);
    for (int side = 0; side < 4; ++side) {
      pose.x = std::round(pose.x + kSquareSide * std::cos(pose.yaw));
      pose.y = std::round(pose.y + kSquareSide * std::sin(pose.yaw));
      keys.push_back(pose);
      pose.yaw += turn * 0.5 * kPi;
      keys.push_back(pose);
    }
  }
  return keys;
}

std::vector<Pose2D> sampleKeyframePath(const std::vector<Pose2D>& keys, int count, double turn_cost_m_per_rad) {
  std::vector<double> cost{0.0};
  for (size_t i = 1; i < keys.size(); ++i)
    cost.push_back(cost.back() + std::hypot(keys[i].x - keys[i - 1].x, keys[i].y - keys[i - 1].y) +
                   turn_cost_m_per_rad * std::abs(keys[i].yaw - keys[i - 1].yaw));
  std::vector<Pose2D> poses;
  size_t segment = 1;
  for (int i = 0; i < count; ++i) {
    const double s = cost.back() * i / count;
    while (segment + 1 < keys.size() && cost[segment] < s) ++segment;
    const double span = cost[segment] - cost[segment - 1];
    const double f = span > 0.0 ? (s - cost[segment - 1]) / span : 0.0;
    const Pose2D& a = keys[segment - 1];
    const Pose2D& b = keys[segment];
    poses.push_back(Pose2D{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.yaw + f * (b.yaw - a.yaw)});
  }
  return poses;
}

}  // namespace wheelchair_nav
