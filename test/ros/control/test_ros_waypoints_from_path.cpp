// waypointsInFrame: a goal path into the controller's pose frame, refusing what it cannot
// drive with a reason (a non-finite position, a goal orientation that is NaN or cannot be
// normalised); an all-zero quaternion still means "any heading". tf2 buffer filled by hand.
#include <gtest/gtest.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/buffer.h>

#include <cmath>
#include <stdexcept>

#include "wheelchair_nav/ros/control/waypoints_from_path.hpp"

namespace wheelchair_nav {
namespace {

nav_msgs::Path pathTo(const std::string& frame, double x, double y, double qx, double qy, double qz, double qw) {
  nav_msgs::Path path;
  path.header.frame_id = frame;
  geometry_msgs::PoseStamped first;
  first.pose.position.x = 0.5;
  first.pose.orientation.w = 1.0;
  path.poses.push_back(first);
  geometry_msgs::PoseStamped goal;
  goal.pose.position.x = x;
  goal.pose.position.y = y;
  goal.pose.orientation.x = qx;
  goal.pose.orientation.y = qy;
  goal.pose.orientation.z = qz;
  goal.pose.orientation.w = qw;
  path.poses.push_back(goal);
  return path;
}

std::string refusal(const nav_msgs::Path& path, const tf2_ros::Buffer& buffer) {
  try {
    waypointsInFrame(path, "odom", buffer, 0.0);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

class WaypointsFromPath : public ::testing::Test {
 protected:
  void SetUp() override {
    geometry_msgs::TransformStamped map_to_odom;  // odom 1 m ahead of map, turned by 90 degrees
    map_to_odom.header.frame_id = "odom";
    map_to_odom.child_frame_id = "map";
    map_to_odom.header.stamp = ros::Time(10.0);
    map_to_odom.transform.translation.x = 1.0;
    tf2::Quaternion q;
    q.setRPY(0, 0, M_PI / 2);
    map_to_odom.transform.rotation.x = q.x();
    map_to_odom.transform.rotation.y = q.y();
    map_to_odom.transform.rotation.z = q.z();
    map_to_odom.transform.rotation.w = q.w();
    buffer.setTransform(map_to_odom, "test", true);
  }
  tf2_ros::Buffer buffer;
};

TEST_F(WaypointsFromPath, ConvertsIntoThePoseFrameWithTheGoalHeading) {
  const std::vector<Waypoint> w = waypointsInFrame(pathTo("map", 2.0, 0.0, 0, 0, 0, 1), "odom", buffer, 0.0);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w[1].x, 1.0, 1e-9);
  EXPECT_NEAR(w[1].y, 2.0, 1e-9);
  ASSERT_TRUE(w[1].yaw);
  EXPECT_NEAR(*w[1].yaw, M_PI / 2, 1e-9);
  EXPECT_FALSE(w[0].yaw);
  EXPECT_FALSE(waypointsInFrame(pathTo("odom", 2.0, 0.0, 0, 0, 0, 0), "odom", buffer, 0.0)[1].yaw)
      << "an all-zero quaternion means any heading";
}

TEST_F(WaypointsFromPath, UnnormalisedButValidOrientationIsNormalised) {
  const std::vector<Waypoint> w = waypointsInFrame(pathTo("odom", 2.0, 0.0, 0, 0, 2, 2), "odom", buffer, 0.0);
  ASSERT_TRUE(w[1].yaw);
  EXPECT_NEAR(*w[1].yaw, M_PI / 2, 1e-9);
}

TEST_F(WaypointsFromPath, RefusesANaNGoalOrientationWithAReason) {
  for (const std::string frame : {"odom", "map"}) {
    SCOPED_TRACE(frame);
    EXPECT_EQ(refusal(pathTo(frame, 2.0, 0.0, 0, 0, std::nan(""), 1), buffer),
              "the goal orientation is not finite (0, 0, nan, 1)");
    EXPECT_EQ(refusal(pathTo(frame, 2.0, 0.0, 0, 0, 0, INFINITY), buffer),
              "the goal orientation is not finite (0, 0, 0, inf)");
    EXPECT_EQ(refusal(pathTo(frame, 2.0, 0.0, 0, 0, 1e-12, 0), buffer),
              "the goal orientation (0, 0, 1e-12, 0) cannot be normalised");
  }
}

TEST_F(WaypointsFromPath, RefusesANonFinitePosition) {
  EXPECT_EQ(refusal(pathTo("odom", std::nan(""), 0.0, 0, 0, 0, 1), buffer), "waypoint 1 is not finite (nan, 0)");
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
