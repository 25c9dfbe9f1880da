// The Kinect driver replaying a fakenect recording with known motion (test/kinect_fakenect.test):
// at least 90 % of the frames registered by the ICP odometry, the recording's motion recovered
// within 2 cm and 1 deg, the driver's image and camera_info as REP-118 and the chair say, all
// frames delivered, and "device lost" on /diagnostics once the recording ends.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <nodelet/NodeletLoad.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "rostest_utils.hpp"
#include "wheelchair_nav/IcpIncrement.h"
#include "wheelchair_nav/localization/encoder/chair_profile.hpp"
#include "wheelchair_nav/simulation/simulated_fakenect_recording.hpp"
#include "wheelchair_nav/simulation/world.hpp"
#include "wheelchair_nav/ros/common/transform_conversions.hpp"

using namespace wheelchair_nav;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFrameRate = 30.0;
// Facing the furniture behind the lab's start (desk, pillar, shelves, cabinet 1 - 3 m away: no
// direction left to the prior, which here is only the last increment): 0.5 s still, backing
// away on an arc of 0.6 m and 26 deg in 3 s, 0.5 s still.
const Pose2D kStart{0.0, 0.0, kPi};
const DriveSegment kDrive{3.0, -0.2, 0.15};
constexpr double kStill = 0.5;

/// Subscribers of each topic, from the master.
std::set<std::string> subscribedTopics() {
  XmlRpc::XmlRpcValue request, response, payload;
  request[0] = ros::this_node::getName();
  std::set<std::string> topics;
  if (!ros::master::execute("getSystemState", request, response, payload, false)) return topics;
  XmlRpc::XmlRpcValue& subscribers = payload[1];
  for (int i = 0; i < subscribers.size(); ++i)
    if (subscribers[i][1].size() > 0) topics.insert(static_cast<std::string>(subscribers[i][0]));
  return topics;
}

struct Observed {
  std::mutex mutex;
  std::vector<IcpIncrement::ConstPtr> increments;
  sensor_msgs::Image::ConstPtr image;
  sensor_msgs::CameraInfo::ConstPtr info;
  bool driver_streamed = false;
  bool driver_lost = false;  // ERROR "device lost" after it streamed
  std::string driver_status;
  long driver_frames = -1;
};

}  // namespace

class KinectFakenectTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::NodeHandle pnh("~");
    ASSERT_TRUE(pnh.getParam("dump_dir", dump_dir_));
    ASSERT_TRUE(pnh.getParam("chair_file", chair_file_));
    ASSERT_TRUE(pnh.getParam("world_file", world_file_));
    ASSERT_TRUE(pnh.getParam("manager", manager_));
    ASSERT_TRUE(pnh.getParam("driver", driver_));
  }
  void TearDown() override { std::filesystem::remove_all(dump_dir_); }

  std::string dump_dir_, chair_file_, world_file_, manager_, driver_;
};

TEST_F(KinectFakenectTest, ReplayedRecordingRegistersAndRecoversTheMotion) {
  // 1. The recording, with its known motion.
  const World world = loadWorldYaml(world_file_);
  const ChairProfile chair = loadChairProfile(chair_file_);
  SimulatedRecordingOptions options;
  options.camera = *chair.camera("odom_camera");
  options.camera.intrinsics = kinectV1DepthIntrinsics();  // what the driver's camera_info says
  options.frame_rate = kFrameRate;
  options.script = stillDriveStill(kStill, kDrive, kStill);
  options.start = kStart;
  options.seed = 7;
  const std::vector<StampedPose2D> truth = recordSimulatedFakenectDump(world, options, dump_dir_);
  const size_t frames = truth.size();
  const Pose2D motion = truth.front().pose.inverse() * truth.back().pose;
  ROS_INFO("kinect_fakenect: %zu frames in %s; motion x %.3f m, y %.3f m, yaw %.2f deg", frames, dump_dir_.c_str(),
           motion.x, motion.y, motion.yaw * 180.0 / kPi);

  // 2. Listen to the chain's end and the driver.
  ros::NodeHandle nh;
  Observed seen;
  ros::Subscriber inc_sub = nh.subscribe<IcpIncrement>("icp_odometry/increment", 500, [&](const IcpIncrement::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(seen.mutex);
    seen.increments.push_back(m);
  });
  ros::Subscriber image_sub = nh.subscribe<sensor_msgs::Image>("odom_camera/depth/image_raw", 1, [&](const sensor_msgs::Image::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(seen.mutex);
    if (!seen.image) seen.image = m;
  });
  ros::Subscriber info_sub = nh.subscribe<sensor_msgs::CameraInfo>("odom_camera/depth/camera_info", 1, [&](const sensor_msgs::CameraInfo::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(seen.mutex);
    if (!seen.info) seen.info = m;
  });
  ros::Subscriber diag_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 50, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
    for (const auto& s : m->status) {
      if (s.name.find("Kinect odom_camera") == std::string::npos) continue;
      std::lock_guard<std::mutex> lock(seen.mutex);
      seen.driver_status = s.message;
      if (s.level == diagnostic_msgs::DiagnosticStatus::OK) seen.driver_streamed = true;
      if (seen.driver_streamed && s.level == diagnostic_msgs::DiagnosticStatus::ERROR &&
          s.message.find("device lost") != std::string::npos)
        seen.driver_lost = true;
      for (const auto& kv : s.values)
        if (kv.key == "frames") seen.driver_frames = std::stol(kv.value);
    }
  });

  // 3. Load the driver once depth_to_cloud and the ICP odometry listen (and so do we).
  ASSERT_TRUE(testing_utils::waitFor([] {
    const std::set<std::string> t = subscribedTopics();
    return t.count("/odom_camera/depth/image_raw") && t.count("/odom_camera/depth/points") &&
           t.count("/odom_camera/depth/camera_info") && t.count("/icp_odometry/increment");
  }, 60.0, 60.0)) << "depth_to_cloud and icp_odometry did not start";
  nodelet::NodeletLoad load;
  load.request.name = driver_;
  load.request.type = "wheelchair_nav/kinect_driver";
  ASSERT_TRUE(ros::service::waitForService(manager_ + "/load_nodelet", ros::Duration(30.0)));
  ASSERT_TRUE(ros::service::call(manager_ + "/load_nodelet", load)) << "the manager refused kinect_driver";
  ASSERT_TRUE(load.response.success) << "kinect_driver did not load";

  // One image and camera_info are all this node needs (a subscriber more costs the driver a
  // serialisation per frame).
  testing_utils::waitFor([&] {
    std::lock_guard<std::mutex> lock(seen.mutex);
    return seen.image && seen.info;
  }, 10.0, 10.0);
  image_sub.shutdown();
  info_sub.shutdown();

  // 4. The replay takes frames / 30 s; then fakenect ends the stream and the driver says so.
  const double replay = frames / kFrameRate;
  const bool lost = testing_utils::waitFor([&] {
    std::lock_guard<std::mutex> lock(seen.mutex);
    return seen.driver_lost;
  }, replay + 30.0, replay + 30.0);
  ros::WallDuration(1.5).sleep();  // the last clouds through the ICP
  std::lock_guard<std::mutex> lock(seen.mutex);
  EXPECT_TRUE(lost) << "no 'device lost' on /diagnostics after the recording ended; last: " << seen.driver_status;
  EXPECT_EQ(seen.driver_frames, static_cast<long>(frames)) << "the driver did not get every replayed frame";

  // 5. What the driver published.
  ASSERT_TRUE(seen.image && seen.info);
  EXPECT_EQ(seen.image->encoding, sensor_msgs::image_encodings::TYPE_16UC1);
  EXPECT_EQ(seen.image->header.frame_id, "odom_camera_depth_optical_frame");
  EXPECT_EQ(seen.image->width, 640u);
  EXPECT_EQ(seen.image->height, 480u);
  EXPECT_EQ(seen.info->header.frame_id, "odom_camera_depth_optical_frame");
  EXPECT_NEAR(seen.info->K[0], kinectV1DepthIntrinsics().fx, 1e-9);

  // 6. Registered frames, and the motion: the increments chained from the first cloud (in the
  // still lead-in) to the last (in the still end).
  size_t registered = 0;
  Eigen::Isometry3d estimate = Eigen::Isometry3d::Identity();
  for (size_t i = 0; i < seen.increments.size(); ++i) {
    const IcpIncrement& inc = *seen.increments[i];
    if (inc.converged) ++registered;
    if (i > 0) {
      // (The ICP keeps stamps as double seconds: equal to within a microsecond.)
      EXPECT_NEAR((inc.previous_stamp - seen.increments[i - 1]->header.stamp).toSec(), 0.0, 1e-6)
          << "increment " << i << " does not chain";
    }
    estimate = estimate * toIsometry(inc.increment);
  }
  const double ratio = static_cast<double>(registered) / static_cast<double>(frames - 1);
  Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();
  expected.translation() << motion.x, motion.y, 0.0;
  expected.linear() = Eigen::AngleAxisd(motion.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double translation_error = (estimate.translation() - expected.translation()).norm();
  const double rotation_error_deg =
      Eigen::AngleAxisd(expected.linear().transpose() * estimate.linear()).angle() * 180.0 / kPi;
  ROS_INFO("kinect_fakenect: %zu of %zu frame pairs registered (%.1f %%), %zu increments; translation error %.2f cm, "
           "rotation error %.3f deg (estimate x %.4f y %.4f z %.4f m)",
           registered, frames - 1, 100.0 * ratio, seen.increments.size(), 100.0 * translation_error, rotation_error_deg,
           estimate.translation().x(), estimate.translation().y(), estimate.translation().z());
  std::printf("[kinect_fakenect] registered %zu / %zu = %.3f, translation error %.4f m, rotation error %.3f deg\n",
              registered, frames - 1, ratio, translation_error, rotation_error_deg);
  EXPECT_GE(ratio, 0.9);
  EXPECT_LT(translation_error, 0.02);
  EXPECT_LT(rotation_error_deg, 1.0);
}

int main(int argc, char** argv) { return testing_utils::runRosTests(argc, argv, "kinect_fakenect_test", 2); }
