#include "wheelchair_nav/ros/localization/wheel_joints.hpp"

#include <cmath>

namespace wheelchair_nav {

WheelJointPositions wheelJointPositions(const sensor_msgs::JointState& msg, const std::string& left_joint,
                                        const std::string& right_joint) {
  WheelJointPositions p;
  for (size_t i = 0; i < msg.name.size() && i < msg.position.size(); ++i) {
    if (!std::isfinite(msg.position[i])) continue;
    if (msg.name[i] == left_joint && !p.left) p.left = msg.position[i];
    else if (msg.name[i] == right_joint && !p.right) p.right = msg.position[i];
  }
  return p;
}

int64_t wheelAngleToTicks(double rad, uint32_t ticks_per_revolution) {
  return static_cast<int64_t>(std::llround(rad / (2.0 * M_PI) * ticks_per_revolution));
}

}  // namespace wheelchair_nav
