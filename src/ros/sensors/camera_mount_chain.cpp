#include "wheelchair_nav/ros/sensors/camera_mount_chain.hpp"

#include <cstdio>
#include <stdexcept>

#include "wheelchair_nav/ros/common/transform_conversions.hpp"

namespace wheelchair_nav {
namespace {

// tf2 ignores a leading '/' in frame names.
std::string frameName(const std::string& f) { return !f.empty() && f[0] == '/' ? f.substr(1) : f; }

}  // namespace

void CameraMountChain::add(const geometry_msgs::TransformStamped& t, bool is_static) {
  const std::string child = frameName(t.child_frame_id), parent = frameName(t.header.frame_id);
  const Eigen::Isometry3d T = toIsometry(t.transform);
  auto& links = is_static ? static_links_ : dynamic_links_;
  const auto [it, inserted] = links.try_emplace(child, Link{parent, T, T});
  if (inserted) return;
  Link& link = it->second;
  if (is_static) link = Link{parent, T, T};  // a static transform sent again replaces the old one, as in tf2
  else {
    link.parent_changed = link.parent_changed || link.parent != parent;
    link.parent = parent;
    link.latest = T;
  }
}

Eigen::Isometry3d CameraMountChain::lookup(const std::string& base_frame, const std::string& frame) const {
  const std::string base = frameName(base_frame);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();  // T_f_frame
  std::string f = frameName(frame);
  for (size_t depth = 0; f != base; ++depth) {
    if (depth > static_links_.size() + dynamic_links_.size())
      throw std::runtime_error("the transforms above '" + frameName(frame) + "' form a loop");
    const auto s = static_links_.find(f);
    const auto d = dynamic_links_.find(f);
    if (s == static_links_.end() && d == dynamic_links_.end())
      throw std::runtime_error("nothing publishes the parent of '" + f + "' on /tf_static or /tf");
    const bool is_static = s != static_links_.end();
    const Link& link = is_static ? s->second : d->second;
    if (!is_static) {
      if (link.parent_changed)
        throw std::runtime_error("'" + f + "' has more than one parent on /tf: not a fixed mount");
      const Eigen::Isometry3d motion = link.first.inverse() * link.latest;
      const double metres = motion.translation().norm(), rad = Eigen::AngleAxisd(motion.linear()).angle();
      if (metres > kMaxMotionM || rad > kMaxMotionRad) {
        char what[96];
        std::snprintf(what, sizeof what, "moved by %.4f m / %.3f deg", metres, rad * 180.0 / M_PI);
        throw std::runtime_error(link.parent + " -> " + f + " on /tf " + what +
                                 " during the bag: the offline tools need a fixed mount");
      }
    }
    T = link.latest * T;
    f = link.parent;
  }
  return T;
}

}  // namespace wheelchair_nav
