// Looping-bag behaviour of the encoder odometry: when the readings' stamps jump back, it
// resets to the origin (and says so) instead of integrating garbage; outputs keep the
// input stamps. One late reading alone is no jump back: it is dropped, the odometry goes on.
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <cmath>
#include <mutex>

#include "rostest_utils.hpp"
#include "wheelchair_nav/WheelEncoders.h"

namespace wheelchair_nav {

class OdometryTimeJump : public ::testing::Test {
 protected:
  void SetUp() override {
    pub_ = nh_.advertise<WheelEncoders>("wheel_encoders", 100);
    sub_ = nh_.subscribe<nav_msgs::Odometry>("odom", 100, [this](const nav_msgs::Odometry::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      received_.push_back(*m);
    });
    ASSERT_TRUE(testing_utils::waitFor([this] { return pub_.getNumSubscribers() > 0 && sub_.getNumPublishers() > 0; },
                                       30.0, 30.0));
  }
  // Reading i of a pass of the "bag": straight driving at 0.3 m/s from stamp `start` s.
  void playReading(int i, double start = 100.0) {
    const double metres_per_tick = 2.0 * M_PI * 0.17 / 4096;
    WheelEncoders msg;
    msg.header.stamp = ros::Time(start + 0.01 * i);
    msg.left_ticks = msg.right_ticks = static_cast<int32_t>(std::lround(0.003 * i / metres_per_tick));
    msg.ticks_per_revolution = 4096;
    pub_.publish(msg);
    ros::WallDuration(0.002).sleep();
  }
  // One pass of the "bag": 2 s of straight driving at 0.3 m/s from stamp `start` s.
  void playPass(double start = 100.0) {
    for (int i = 0; i <= 200; ++i) playReading(i, start);
  }
  size_t count() {
    std::lock_guard<std::mutex> lock(mutex_);
    return received_.size();
  }

  ros::NodeHandle nh_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
  std::mutex mutex_;
  std::vector<nav_msgs::Odometry> received_;
};

TEST_F(OdometryTimeJump, ResetsOnLoopInsteadOfIntegratingGarbage) {
  playPass();
  ASSERT_TRUE(testing_utils::waitFor([this] { return count() >= 201; }, 10.0, 10.0));
  playPass();  // the loop: stamps restart at 100 s and the counters at 0
  ASSERT_TRUE(testing_utils::waitFor([this] { return count() >= 402; }, 10.0, 10.0));

  std::lock_guard<std::mutex> lock(mutex_);
  const nav_msgs::Odometry& end_of_first = received_[200];
  const nav_msgs::Odometry& start_of_second = received_[201];
  const nav_msgs::Odometry& end_of_second = received_.back();
  EXPECT_NEAR(end_of_first.pose.pose.position.x, 0.6, 0.01);
  EXPECT_DOUBLE_EQ(end_of_first.header.stamp.toSec(), 102.0);
  // After the jump: at the origin again, stamped as the input, then the same 0.6 m again
  // (without the reset the counters' drop would have been read as driving 0.6 m backwards).
  EXPECT_DOUBLE_EQ(start_of_second.header.stamp.toSec(), 100.0);
  EXPECT_NEAR(start_of_second.pose.pose.position.x, 0.0, 1e-9);
  EXPECT_NEAR(end_of_second.pose.pose.position.x, 0.6, 0.01);
  for (const auto& m : received_) {
    ASSERT_TRUE(std::isfinite(m.pose.pose.position.x) && std::isfinite(m.pose.pose.position.y));
    EXPECT_EQ(m.header.frame_id, "odom");
    EXPECT_EQ(m.child_frame_id, "base_link");
  }
}

// A reading 0.6 s late (beyond max_reorder, 0.5 s) between in-order ones: dropped, no reset
// to the origin (it used to be one, and the rest was integrated from it). The readings go on
// from where the loop case left the stream (102 s, 0.6 m).
TEST_F(OdometryTimeJump, OneLateReadingIsDroppedNotAReset) {
  for (int i = 201; i <= 300; ++i) playReading(i);
  ASSERT_TRUE(testing_utils::waitFor([this] { return count() >= 100; }, 10.0, 10.0));
  playReading(240);  // stamped 102.4 s, after 103.0 s
  for (int i = 301; i <= 400; ++i) playReading(i);
  ASSERT_TRUE(testing_utils::waitFor([this] { return count() >= 200; }, 10.0, 10.0));
  testing_utils::waitFor([] { return false; }, 0.3, 0.3);
  std::lock_guard<std::mutex> lock(mutex_);
  EXPECT_EQ(received_.size(), 200u) << "the late reading was published";
  for (size_t i = 1; i < received_.size(); ++i) {
    EXPECT_GT(received_[i].header.stamp, received_[i - 1].header.stamp) << "output " << i;
    ASSERT_GT(received_[i].pose.pose.position.x, received_[i - 1].pose.pose.position.x) << "output " << i << ": reset?";
  }
  EXPECT_NEAR(received_.back().pose.pose.position.x - received_.front().pose.pose.position.x, 0.597, 0.01);
}

}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  return wheelchair_nav::testing_utils::runRosTests(argc, argv, "odometry_time_jump_test", 1);
}
