// ObstacleViewGate: an obstacle cloud with too few valid points (empty, all NaN, a covered lens)
// or the same frame again (a frozen camera) is no view; a real one is.
#include <gtest/gtest.h>

#include "wheelchair_nav/ros/control/obstacle_view_gate.hpp"

namespace wheelchair_nav {
namespace {

sensor_msgs::PointCloud2 organised(uint32_t width, uint32_t height, double stamp = 100.0) {
  sensor_msgs::PointCloud2 msg;
  msg.header.stamp = ros::Time(stamp);
  msg.width = width;
  msg.height = height;
  return msg;  // the gate reads the size; the points come as stridedFinitePoints gives them
}

std::vector<Eigen::Vector3f> points(size_t n, float x) {
  std::vector<Eigen::Vector3f> p;
  for (size_t i = 0; i < n; ++i) p.emplace_back(x + 0.001f * static_cast<float>(i), 0.0f, 0.5f);
  return p;
}

TEST(ObstacleViewGate, BlindOrFrozenCloudsAreNoView) {
  ObstacleViewGate gate(ObstacleStopConfig{}, 4, 0.05);  // 640 x 480 at stride 4: 19200 sampled
  const sensor_msgs::PointCloud2 cloud = organised(640, 480);
  EXPECT_EQ(gate.problem(cloud, points(15000, 1.0f), 100.0), "");
  EXPECT_EQ(gate.problem(cloud, points(15000, 1.1f), 100.0), "");  // noise: every real frame differs
  EXPECT_EQ(gate.problem(cloud, points(15000, 1.1f), 100.0), "the same frame again (a frozen camera)");
  EXPECT_EQ(gate.problem(cloud, {}, 100.0), "0% valid points (needs 10%): a blind or covered camera?");  // all NaN
  EXPECT_EQ(gate.problem(cloud, {}, 100.0), "0% valid points (needs 10%): a blind or covered camera?");  // not "frozen"
  EXPECT_EQ(gate.problem(organised(0, 0), {}, 100.0), "an empty cloud");
  EXPECT_EQ(gate.problem(cloud, points(15000, 1.2f), 100.0), "");
}

// A cloud stamped ahead is no view: kept, it would count as fresh once the clock caught up with
// its stamp, however long the camera had been dead by then.
TEST(ObstacleViewGate, ACloudStampedAheadIsNoView) {
  ObstacleViewGate gate(ObstacleStopConfig{}, 4, 0.05);
  EXPECT_EQ(gate.problem(organised(640, 480, 105.0), points(15000, 1.0f), 100.0), "stamped 5.00 s in the future");
  EXPECT_EQ(gate.problem(organised(640, 480, 100.04), points(15000, 1.1f), 100.0), "");  // within the tolerance
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
