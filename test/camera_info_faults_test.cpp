// A NaN / Inf CameraInfo in the nodelet manager that hosts the whole fused stack. First a
// second ICP odometry loaded into that manager whose FIRST camera_info is NaN (the stack's own
// ICP got the simulator's good one before this node started): the manager survives and the
// probe says why. Then bad infos on the odometry and the obstacle camera's camera_info,
// between the simulator's good ones: the ICP's /diagnostics name them, and the ICP, the EKF
// and the obstacle camera's cloud keep publishing.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <nodelet/NodeletList.h>
#include <nodelet/NodeletLoad.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/PointCloud2.h>

#include <algorithm>
#include <limits>
#include <mutex>

#include "latest_message.hpp"
#include "rostest_utils.hpp"
#include "wheelchair_nav/IcpIncrement.h"
#include "wheelchair_nav/IncrementFusion.h"

namespace wheelchair_nav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kWallLimit = 40.0;  // the clock is the simulator's: it stops if the manager dies

sensor_msgs::CameraInfo badInfo(const std::string& frame, double fx, double cx) {
  sensor_msgs::CameraInfo info;
  info.header.frame_id = frame;
  info.header.stamp = ros::Time::now();
  info.width = 640;
  info.height = 480;
  info.K = {fx, 0, cx, 0, 525.0, 239.5, 0, 0, 1};
  info.P = {fx, 0, cx, 0, 0, 525.0, 239.5, 0, 0, 0, 1, 0};
  return info;
}

/// The statuses of the nodelet `node` (e.g. "icp_odometry": the updater drops the leading /) on /diagnostics, message and
/// values as one text.
class NodeDiagnostics {
 public:
  NodeDiagnostics(ros::NodeHandle& nh, const std::string& node)
      : prefix_(node + ":"),
        sub_(nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 50, [this](const auto& m) { onArray(*m); })) {}
  bool mentions(const std::string& a, const std::string& b) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return text_.find(a) != std::string::npos && text_.find(b) != std::string::npos;
  }
  std::string text() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return text_;
  }

 private:
  void onArray(const diagnostic_msgs::DiagnosticArray& array) {
    for (const auto& s : array.status) {
      if (s.name.rfind(prefix_, 0) != 0) continue;
      std::string all = s.name + ": " + s.message;
      for (const auto& kv : s.values) all += "; " + kv.key + " = " + kv.value;
      std::lock_guard<std::mutex> lock(mutex_);
      text_ += all + "\n";
      if (text_.size() > 20000) text_.erase(0, text_.size() - 20000);
    }
  }
  const std::string prefix_;
  mutable std::mutex mutex_;
  std::string text_;
  ros::Subscriber sub_;
};

bool managerLists(ros::NodeHandle& nh, const std::string& nodelet) {
  nodelet::NodeletList list;
  if (!ros::service::call("wheelchair_nav_manager/list", list)) return false;
  return std::any_of(list.response.nodelets.begin(), list.response.nodelets.end(),
                     [&](const std::string& n) { return n.find(nodelet) != std::string::npos; });
}

}  // namespace

TEST(CameraInfoFaults, AFirstNanCameraInfoDoesNotKillTheManager) {
  ros::NodeHandle nh;
  // The stack's ICP parameters for the probe, its camera_info a topic of this test's.
  XmlRpc::XmlRpcValue icp_params;
  ASSERT_TRUE(ros::param::get("/icp_odometry", icp_params));
  ros::param::set("/icp_probe", icp_params);
  ros::Publisher probe_info = nh.advertise<sensor_msgs::CameraInfo>("icp_probe_camera_info", 1, true);
  probe_info.publish(badInfo("odom_camera_depth_optical_frame", kNaN, 319.5));
  NodeDiagnostics diagnostics(nh, "icp_probe");
  nodelet::NodeletLoad load;
  load.request.name = "/icp_probe";
  load.request.type = "wheelchair_nav/icp_odometry";
  load.request.remap_source_args = {"camera_info", "points", "icp_odometry/increment"};
  load.request.remap_target_args = {"icp_probe_camera_info", "odom_camera/depth/points", "icp_probe/increment"};
  ASSERT_TRUE(ros::service::waitForService("wheelchair_nav_manager/load_nodelet", ros::Duration(30.0)));
  ASSERT_TRUE(ros::service::call("wheelchair_nav_manager/load_nodelet", load) && load.response.success);
  EXPECT_TRUE(testing_utils::waitFor([&] { return diagnostics.mentions("camera_info", "fx"); }, 10.0, kWallLimit))
      << "the probe's diagnostics never named the NaN fx camera_info; they said:\n" << diagnostics.text();
  ASSERT_TRUE(managerLists(nh, "icp_probe")) << "the nodelet manager died on the probe's NaN camera_info";
}

TEST(CameraInfoFaults, NanCameraInfoRefusedAndTheStackKeepsRunning) {
  ros::NodeHandle nh;
  ros::Publisher odom_info = nh.advertise<sensor_msgs::CameraInfo>("odom_camera/depth/camera_info", 1, true);
  ros::Publisher obstacle_info = nh.advertise<sensor_msgs::CameraInfo>("obstacle_camera/depth/camera_info", 1, true);
  bool nan_fx = true;
  std::mutex mutex;
  auto publishBad = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    odom_info.publish(nan_fx ? badInfo("odom_camera_depth_optical_frame", kNaN, 319.5)
                             : badInfo("odom_camera_depth_optical_frame", 525.0, kInf));
    obstacle_info.publish(badInfo("obstacle_camera_depth_optical_frame", kNaN, kInf));
  };
  publishBad();
  // Wall time: bad infos keep coming, between the simulator's good ones, whatever the clock does.
  ros::WallTimer bad_timer = nh.createWallTimer(ros::WallDuration(0.05), [&](const ros::WallTimerEvent&) { publishBad(); });

  NodeDiagnostics diagnostics(nh, "icp_odometry");
  testing_utils::LatestMessage<IcpIncrement> increments(nh, "icp_odometry/increment", 50);
  testing_utils::LatestMessage<IncrementFusion> fusions(nh, "ekf_correction/fusion", 50);
  testing_utils::LatestMessage<sensor_msgs::PointCloud2> obstacle_clouds(nh, "obstacle_camera/depth/points", 5);

  EXPECT_TRUE(testing_utils::waitFor([&] { return diagnostics.mentions("camera_info", "fx"); }, 30.0, kWallLimit))
      << "the ICP's diagnostics never named the NaN fx camera_info; they said:\n" << diagnostics.text();
  {
    std::lock_guard<std::mutex> lock(mutex);
    nan_fx = false;  // now an infinite principal point
  }
  EXPECT_TRUE(testing_utils::waitFor([&] { return diagnostics.mentions("camera_info", "cx"); }, 30.0, kWallLimit))
      << "the ICP's diagnostics never named the Inf cx camera_info; they said:\n" << diagnostics.text();

  // With the bad infos still coming, the stack runs on the good ones.
  const int increments_before = increments.count(), fusions_before = fusions.count(),
            clouds_before = obstacle_clouds.count();
  EXPECT_TRUE(testing_utils::waitFor([&] {
    return increments.count() >= increments_before + 5 && fusions.count() >= fusions_before + 5 &&
           obstacle_clouds.count() >= clouds_before + 5;
  }, 20.0, kWallLimit)) << "after the bad camera_info: " << increments.count() - increments_before << " ICP increments, "
                        << fusions.count() - fusions_before << " EKF fusions, " << obstacle_clouds.count() - clouds_before
                        << " obstacle clouds";
  EXPECT_TRUE(managerLists(nh, "icp_odometry")) << "the nodelet manager does not answer (or lost icp_odometry)";
  EXPECT_TRUE(managerLists(nh, "obstacle_camera_depth_to_cloud")) << "the manager lost the obstacle camera's depth_to_cloud";
}

}  // namespace wheelchair_nav

int main(int argc, char** argv) { return wheelchair_nav::testing_utils::runRosTests(argc, argv, "camera_info_faults_test", 2); }
