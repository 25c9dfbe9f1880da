// Why a cloud did not get through the tf2_ros::MessageFilter, as the ICP odometry and the
// mapper log it: an unknown frame, a stamp older than the tf buffer, a stamp from the future,
// tf arriving too late. No master: a tf2_ros::Buffer filled by hand.
#include <gtest/gtest.h>
#include <ros/time.h>

#include "identity_transform.hpp"
#include "wheelchair_nav/ros/sensors/filtered_cloud_subscriber.hpp"

namespace wheelchair_nav {
namespace {

namespace why = tf2_ros::filter_failure_reasons;

class TfFilterDrops : public ::testing::Test {
 protected:
  void SetUp() override {
    for (double s = 90.0; s <= 100.0; s += 0.5) {
      buffer_.setTransform(testing_tf::identityTransform("odom", "camera", ros::Time(s)), "test");
    }
  }
  std_msgs::Header header(const std::string& frame, double stamp) {
    std_msgs::Header h;
    h.frame_id = frame;
    h.stamp = ros::Time(stamp);
    return h;
  }
  tf2_ros::Buffer buffer_{ros::Duration(10.0)};
  const ros::Time now_{100.0};
};

TEST_F(TfFilterDrops, NamesTheUnknownFrame) {
  EXPECT_EQ(tfFilterDropReason(buffer_, "odom", header("bogus_frame", 99.0), why::Unknown, now_),
            "frame 'bogus_frame' unknown to tf");
  EXPECT_EQ(tfFilterDropReason(buffer_, "odom", header("/bogus_frame", 99.0), why::Unknown, now_),
            "frame 'bogus_frame' unknown to tf");
  EXPECT_EQ(tfFilterDropReason(buffer_, "odom", header("", 99.0), why::EmptyFrameID, now_), "empty frame_id");
}

// At start-up a frame can be known (its extrinsic is there) without the chain to the target
// (map -> odom before the first correction): that, not the age the cloud reached waiting.
TEST_F(TfFilterDrops, NamesAMissingChainToTheTarget) {
  buffer_.setTransform(testing_tf::identityTransform("base_link", "obstacle_camera", ros::Time(95.0)), "test", true);
  EXPECT_EQ(tfFilterDropReason(buffer_, "odom", header("obstacle_camera", 80.0), why::OutTheBack, now_),
            "no odom -> obstacle_camera in tf yet");
}

TEST_F(TfFilterDrops, NamesStampsTooOldOrInTheFuture) {
  EXPECT_EQ(tfFilterDropReason(buffer_, "odom", header("camera", 70.0), why::OutTheBack, now_),
            "stamped 30.0 s in the past: older than the tf buffer");
  // Pushed off the queue, but older than the buffer all the same.
  EXPECT_EQ(tfFilterDropReason(buffer_, "odom", header("camera", 70.0), why::Unknown, now_),
            "stamped 30.0 s in the past: older than the tf buffer");
  EXPECT_EQ(tfFilterDropReason(buffer_, "odom", header("camera", 105.0), why::Unknown, now_),
            "stamped 5.0 s in the future");
  const std::string late = tfFilterDropReason(buffer_, "odom", header("camera", 99.9), why::Unknown, now_);
  EXPECT_NE(late.find("no odom -> camera at its stamp"), std::string::npos) << late;
}

TEST(FutureStamp, OnlyBeyondTheTolerance) {
  EXPECT_EQ(futureStampProblem(ros::Time(100.4), ros::Time(100.0), 0.5), "");
  EXPECT_EQ(futureStampProblem(ros::Time(90.0), ros::Time(100.0), 0.5), "");
  EXPECT_EQ(futureStampProblem(ros::Time(105.0), ros::Time(100.0), 0.5), "stamped 5.0 s in the future");
  EXPECT_EQ(futureStampProblem(ros::Time(100.1), ros::Time(100.0), 0.0), "stamped 0.1 s in the future");
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::Time::init();
  return RUN_ALL_TESTS();
}
