// reconfiguredWithinChair / reportInForce: a live retuning of the base controller stays within
// the chair profile's limits, is refused when stop_distance would not cover the stopping
// distance, and the server reports the values in force.
#include <gtest/gtest.h>

#include "wheelchair_nav/ros/control/controller_reconfigure.hpp"

namespace wheelchair_nav {
namespace {

BaseControllerConfig asked(const RotateTranslateConfig& k) {
  BaseControllerConfig c = BaseControllerConfig::__getDefault__();
  reportInForce(c, k);
  return c;
}

TEST(ControllerReconfigure, LimitsAboveTheChairsAreClampedAndReportedInForce) {
  BaseControllerNodeConfig node;  // the paper chair's 0.3 m/s, 0.3 m/s^2 (the struct defaults)
  BaseControllerConfig c = asked(node.control);
  c.max_linear_velocity = 2.0;
  c.rotation_gain = 2.5;
  const ReconfigureOutcome r = reconfiguredWithinChair(node.control, c, node);
  EXPECT_EQ(r.refused, "");
  ASSERT_EQ(r.clamped.size(), 1u);
  EXPECT_EQ(r.clamped[0].name, "max_linear_velocity");
  EXPECT_EQ(r.config.max_linear_velocity, 0.3);
  EXPECT_EQ(r.config.rotation_gain, 2.5);
  reportInForce(c, r.config);
  EXPECT_EQ(c.max_linear_velocity, 0.3);
}

TEST(ControllerReconfigure, AStoppingDistanceBeyondStopDistanceIsRefusedWithTheObstacleStopOn) {
  BaseControllerNodeConfig node;
  BaseControllerConfig c = asked(node.control);
  c.max_linear_acceleration = 0.05;  // braking 0.9 m from 0.3 m/s: more than stop_distance 0.65 m
  EXPECT_EQ(reconfiguredWithinChair(node.control, c, node).refused, "");  // no obstacle stop: nothing to cover
  node.safety.watch_obstacles = true;
  const std::string refused = reconfiguredWithinChair(node.control, c, node).refused;
  EXPECT_EQ(refused.rfind("stop_distance: 0.65 m is shorter than the stopping distance", 0), 0u) << refused;
  c.min_linear_velocity = 0.5;  // invalid on its own: the core's reason
  c.max_linear_acceleration = 0.3;
  EXPECT_NE(reconfiguredWithinChair(node.control, c, node).refused.find("min_linear_velocity"), std::string::npos);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
