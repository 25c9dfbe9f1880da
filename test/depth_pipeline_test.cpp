// The depth path of both simulated Kinects: image_raw (16UC1 mm) + camera_info through
// depth_to_cloud (depth_clouds.launch) must give organised 640 x 480 clouds in the optical
// frames, at 30 Hz of sim time, that see the lab (most pixels valid, in range). With
// lockstep every rendered image must come out as a cloud.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <map>
#include <mutex>
#include <algorithm>
#include <iterator>
#include <set>

#include "rostest_utils.hpp"

namespace wheelchair_nav {

// The Kinect model gates the true depth to 0.5-4.5 m, then adds axial noise (sigma =
// 1.425e-3 z^2) and disparity quantisation (z^2 * 0.125 / (580 * 0.075)): measured depths
// stay within 5 sigma plus one step of that window.
constexpr double kStep45 = 4.5 * 4.5 * 0.125 / (580.0 * 0.075);
constexpr float kMaxMeasurable = static_cast<float>(4.5 + 5 * 1.425e-3 * 4.5 * 4.5 + kStep45);
constexpr float kMinMeasurable = static_cast<float>(0.5 - 5 * 1.425e-3 * 0.25 - 0.25 * 0.125 / (580.0 * 0.075));

constexpr int kWarmupClouds = 10;

struct CameraStats {
  int clouds = 0, images = 0;
  std::set<double> cloud_stamps, image_stamps;
  double first_stamp = -1, last_stamp = -1;
  bool organised = true, frame_ok = true, bad_range = false;
  double valid_fraction = 0.0;
};

TEST(DepthPipeline, BothKinectsDeliverOrganisedCloudsAt30Hz) {
  ros::NodeHandle nh, pnh("~");
  const bool lockstep = pnh.param("lockstep", false);
  std::mutex mutex;
  std::map<std::string, CameraStats> stats;
  std::vector<ros::Subscriber> subs;
  for (const std::string cam : {"odom_camera", "obstacle_camera"}) {
    subs.push_back(nh.subscribe<sensor_msgs::PointCloud2>(
        // A deep queue and cheap callbacks: at rate 0 the clouds come faster than real time, and
        // a cloud this subscriber dropped would look like one the pipeline lost.
        cam + "/depth/points", 200, [&, cam](const sensor_msgs::PointCloud2::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex);
          CameraStats& s = stats[cam];
          const double t = m->header.stamp.toSec();
          if (s.first_stamp < 0) s.first_stamp = t;
          s.last_stamp = t;
          ++s.clouds;
          s.cloud_stamps.insert(t);
          s.organised = s.organised && m->width == 640 && m->height == 480 && !m->is_dense;
          s.frame_ok = s.frame_ok && m->header.frame_id == cam + "_depth_optical_frame";
          if (s.clouds % 10 != 1) return;  // the points of every 10th cloud
          int valid = 0;
          for (sensor_msgs::PointCloud2ConstIterator<float> z(*m, "z"); z != z.end(); ++z) {
            if (!std::isfinite(*z)) continue;
            ++valid;
            if (*z < kMinMeasurable || *z > kMaxMeasurable) s.bad_range = true;
          }
          s.valid_fraction = static_cast<double>(valid) / (m->width * m->height);
        }));
    subs.push_back(nh.subscribe<sensor_msgs::Image>(cam + "/depth/image_raw", 200,
                                                    [&, cam](const sensor_msgs::Image::ConstPtr& m) {
                                                      std::lock_guard<std::mutex> lock(mutex);
                                                      ++stats[cam].images;
                                                      stats[cam].image_stamps.insert(m->header.stamp.toSec());
                                                    }));
  }
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);

  const auto enough = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return stats["odom_camera"].clouds >= 91 && stats["obstacle_camera"].clouds >= 91;
  };
  ASSERT_TRUE(testing_utils::waitFor(enough, 30.0, 90.0)) << "fewer than 91 clouds from a camera";
  subs.clear();  // freeze the counts
  std::lock_guard<std::mutex> lock(mutex);
  for (const auto& [cam, s] : stats) {
    // The stream's frame rate is the median stamp spacing; in real time a loaded machine may
    // drop a frame now and then (lockstep may not), so delivery is checked separately.
    std::vector<double> gaps;
    for (auto it = std::next(s.cloud_stamps.begin()); it != s.cloud_stamps.end(); ++it) gaps.push_back(*it - *std::prev(it));
    std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
    const double rate = 1.0 / gaps[gaps.size() / 2];
    // Steady state only: the first clouds arrive while depth_image_proc (which subscribes
    // lazily) and the test's subscriptions are still connecting.
    const double window_start = *std::next(s.cloud_stamps.begin(), kWarmupClouds);
    const auto in_window = [&](double t) { return t >= window_start && t <= s.last_stamp; };
    const long clouds_in_window = std::count_if(s.cloud_stamps.begin(), s.cloud_stamps.end(), in_window);
    const double delivered = (clouds_in_window - 1) / ((s.last_stamp - window_start) * 30.0);
    ROS_INFO("%s: %d clouds (%d images) at %.2f Hz of sim time, %.1f %% of frames delivered, %.1f %% valid points",
             cam.c_str(), s.clouds, s.images, rate, 100.0 * delivered, 100.0 * s.valid_fraction);
    EXPECT_TRUE(s.organised) << cam;
    EXPECT_TRUE(s.frame_ok) << cam;
    EXPECT_FALSE(s.bad_range) << cam << ": a point outside the Kinect's 0.5-4.5 m";
    EXPECT_NEAR(rate, 30.0, 0.1) << cam;
    EXPECT_GE(delivered, lockstep ? 0.999 : 0.95) << cam;
    EXPECT_GT(s.valid_fraction, 0.4) << cam;
    if (lockstep) {
      // Once the pipeline is connected, every image the simulator rendered became a cloud.
      int lost = 0;
      for (double t : s.image_stamps)
        if (in_window(t) && !s.cloud_stamps.count(t)) ++lost;
      EXPECT_EQ(lost, 0) << cam << ": frames lost despite lockstep";
    }
    // The extrinsic is on tf, as the rest of the stack needs it.
    EXPECT_TRUE(buffer.canTransform("base_link", cam + "_depth_optical_frame", ros::Time(0), ros::Duration(1.0))) << cam;
  }
}

}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  return wheelchair_nav::testing_utils::runRosTests(argc, argv, "depth_pipeline_test", 2);
}
