// Encoder faults on a perfectly calibrated chair: a wrapping counter or an injected glitch
// must neither make the odometry jump (its poses imply no motion faster than the chair's) nor spoil it (a fault-free ideal run ends within 2 cm).
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <cmath>
#include <mutex>

#include "rostest_utils.hpp"
#include "wheelchair_nav/TrajectoryEvaluation.h"

namespace wheelchair_nav {

TEST(EncoderFaults, OdometryStaysContinuousAndAccurate) {
  ros::NodeHandle nh;
  std::mutex mutex;
  double max_speed = 0.0;  // implied by consecutive odom poses and their stamps
  int messages = 0;
  bool non_finite = false;
  nav_msgs::Odometry last;
  ros::Subscriber odom_sub = nh.subscribe<nav_msgs::Odometry>("odom", 200, [&](const nav_msgs::Odometry::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    const auto& p = m->pose.pose.position;
    non_finite = non_finite || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(m->pose.pose.orientation.z);
    if (messages++ > 0) {
      const auto& q = last.pose.pose.position;
      const double dt = (m->header.stamp - last.header.stamp).toSec();
      if (dt > 0) max_speed = std::max(max_speed, std::hypot(p.x - q.x, p.y - q.y) / dt);
    }
    last = *m;
  });
  const TrajectoryEvaluation::ConstPtr result = testing_utils::waitForEvaluation(nh, "encoder", 200.0);
  ASSERT_TRUE(result != nullptr) << "no evaluation arrived";
  std::lock_guard<std::mutex> lock(mutex);
  ROS_INFO("encoder faults: %d odom messages, fastest apparent motion %.3f m/s, final error %.4f m, %.2f deg", messages, max_speed,
           result->final_pos_err_m, result->heading_err_deg);
  EXPECT_GT(messages, 3000);
  EXPECT_FALSE(non_finite);
  // The controller drives at <= 0.3 m/s; a mishandled wrap or glitch reads as metres in 10 ms.
  EXPECT_LT(max_speed, 0.5);
  EXPECT_NEAR(result->distance_m, 8.0, 0.2);
  EXPECT_LT(result->final_pos_err_m, 0.02);
  EXPECT_LT(result->heading_err_deg, 0.5);
}

}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  return wheelchair_nav::testing_utils::runRosTests(argc, argv, "encoder_faults_test", 2);
}
