// PathGuard's start time: taken at the first non-zero clock (with sim time and no clock yet it
// would be 0: no restart protection), and restarted when time goes back (a bag loop, a
// simulator restart), else every later path would be "stamped before the controller started".
#include <gtest/gtest.h>
#include <tf2_ros/buffer.h>

#include <string>

#include "wheelchair_nav/ros/control/path_guard.hpp"

namespace wheelchair_nav {
namespace {

PathGuard guard(const ros::Time& started) {
  return PathGuard(PathAgeConfig{}, PoseJumpDetector(PoseJumpConfig{}, PoseJumpLimits{0.3, 0.5, 0.3, 0.8, 0.5}), "odom",
                   started);
}

nav_msgs::Path pathStamped(double stamp) {
  nav_msgs::Path path;
  path.header.frame_id = "odom";
  path.header.stamp = ros::Time(stamp);
  geometry_msgs::PoseStamped wp;
  wp.header = path.header;
  wp.pose.position.x = 1.0;
  wp.pose.orientation.w = 1.0;
  path.poses.push_back(wp);
  return path;
}

std::string refusal(const PathGuard& g, double stamp, double now, const tf2_ros::Buffer& tf) {
  std::string refused;
  g.accept(pathStamped(stamp), ros::Time(now), tf, 0.0, &refused);
  return refused;
}

TEST(PathGuard, WithoutAClockAtStartTheStartIsTheFirstClock) {
  tf2_ros::Buffer tf;
  PathGuard g = guard(ros::Time(0));  // use_sim_time, /clock not yet running
  EXPECT_EQ(g.watchClock(ros::Time(0)), "");
  EXPECT_EQ(g.watchClock(ros::Time(100.0)), "");
  // A latched path from a previous run of the controller, 0.5 s before the clock started.
  const std::string why = refusal(g, 99.5, 100.2, tf);
  EXPECT_NE(why.find("before the controller started"), std::string::npos) << why;
  EXPECT_EQ(g.watchClock(ros::Time(100.5)), "") << "time going on keeps the start";
  EXPECT_NE(refusal(g, 99.9, 100.5, tf), "");
  EXPECT_EQ(refusal(g, 100.4, 100.5, tf), "");
}

TEST(PathGuard, TimeGoingBackRestartsTheStart) {
  tf2_ros::Buffer tf;
  PathGuard g = guard(ros::Time(1000.0));
  EXPECT_EQ(g.watchClock(ros::Time(1000.01)), "");
  EXPECT_EQ(g.watchClock(ros::Time(999.98)), "") << "within the future tolerance: no restart";
  const std::string warning = g.watchClock(ros::Time(10.0));  // a bag loop
  EXPECT_NE(warning.find("time went back"), std::string::npos) << warning;
  EXPECT_EQ(refusal(g, 10.0, 10.1, tf), "") << "a path of the new run";
  EXPECT_NE(refusal(g, 9.5, 10.1, tf), "") << "one from before the restart";
}

TEST(PathGuard, UnstampedAndEmptyPaths) {
  tf2_ros::Buffer tf;
  PathGuard g = guard(ros::Time(50.0));
  EXPECT_NE(refusal(g, 0.0, 100.0, tf).find("unstamped"), std::string::npos);
  std::string refused = "x";
  EXPECT_TRUE(g.accept(nav_msgs::Path(), ros::Time(100.0), tf, 0.0, &refused).empty());
  EXPECT_EQ(refused, "") << "an empty path (a stop) is never refused";
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
