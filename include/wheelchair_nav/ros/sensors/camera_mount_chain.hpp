#pragma once
// A camera's extrinsic from a bag's /tf_static and /tf. Only the chain from the camera frame up
// to the base frame is followed, so the odometry's own transforms on /tf (odom -> base_link,
// map -> odom) are never taken for part of a mount. A mount published on /tf (a driver that
// sends it with its frames) must stay put over the bag: the offline tools use one extrinsic.
#include <geometry_msgs/TransformStamped.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <string>

namespace wheelchair_nav {

class CameraMountChain {
 public:
  /// A mount that moves more than this over the bag is refused.
  static constexpr double kMaxMotionM = 1e-3, kMaxMotionRad = 0.1 * M_PI / 180.0;

  void add(const geometry_msgs::TransformStamped& t, bool is_static);
  /// T_base_frame (the latest value of each link; a static link wins over a /tf one). Throws
  /// std::runtime_error naming the link that is missing or moved, or a loop.
  Eigen::Isometry3d lookup(const std::string& base_frame, const std::string& frame) const;

 private:
  struct Link {
    std::string parent;
    Eigen::Isometry3d first, latest;
    bool parent_changed = false;
  };
  std::map<std::string, Link> static_links_, dynamic_links_;  // by child frame
};

}  // namespace wheelchair_nav
