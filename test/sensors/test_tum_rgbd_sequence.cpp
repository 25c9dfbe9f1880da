// TUM RGB-D layout: a simulated sequence written and read back (stamps, poses, depth at 5000
// units per metre, missing pixels), ground-truth interpolation, malformed files, and the
// depth-to-cloud conversion.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "throw_expectations.hpp"
#include "wheelchair_nav/simulation/simulated_kinect.hpp"
#include "wheelchair_nav/simulation/triangle_mesh.hpp"
#include "wheelchair_nav/sensors/depth_decoding.hpp"
#include "wheelchair_nav/sensors/tum_rgbd_sequence.hpp"
#include "wheelchair_nav/sensors/tum_rgbd_writer.hpp"
#include "wheelchair_nav/simulation/world.hpp"

using namespace wheelchair_nav;

namespace {

/// A fresh directory under the system's temporary one, removed at the end of the test.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    const auto tick = std::chrono::steady_clock::now().time_since_epoch().count();
    path_ = std::filesystem::temp_directory_path() / ("wheelchair_nav_tum_" + std::to_string(tick));
    std::filesystem::create_directories(path_);
  }
  ~TemporaryDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST(TumRgbdSequence, SimulatedSequenceRoundTrips) {
  const World world = loadWorldYaml(WHEELCHAIR_NAV_SOURCE_DIR "/worlds/mocap_lab.yaml");
  SimulatedKinect kinect(triangulateWorld(world), CameraIntrinsics{}, KinectNoiseParams{},
                         poseFromXyzRpy({0.30, 0.0, 1.10}, {0.0, 0.20, 0.0}), 3);
  TemporaryDirectory directory;
  std::vector<DepthImage> written;
  std::vector<Eigen::Isometry3d> poses;
  std::vector<double> stamps;
  {
    TumRgbdWriter writer(directory.path());
    for (int i = 0; i < 4; ++i) {
      const Pose2D base{0.5 + 0.01 * i, 0.1, -0.02 * i};
      DepthImage depth;
      depth.width = 640;
      depth.height = 480;
      depth.units_per_metre = 1000.0;  // the simulator's millimetres
      depth.values = kinect.capture(base);
      const double stamp = 1305031102.175304 + i / 30.0;
      writer.addFrame(stamp, depth, planarToIsometry(base) * kinect.baseToOptical());
      written.push_back(depth);
      poses.push_back(planarToIsometry(base) * kinect.baseToOptical());
      stamps.push_back(stamp);
    }
    EXPECT_EQ(writer.frames(), 4u);
    EXPECT_THROW(writer.addFrame(stamps.back(), written.back(), poses.back()), std::invalid_argument);
  }
  EXPECT_TRUE(std::filesystem::exists(directory.path() + "/depth.txt"));
  EXPECT_TRUE(std::filesystem::exists(directory.path() + "/groundtruth.txt"));

  const TumRgbdSequence sequence(directory.path());
  ASSERT_EQ(sequence.size(), 4u);
  const CameraIntrinsics intrinsics;
  for (size_t i = 0; i < sequence.size(); ++i) {
    const TumRgbdFrame& frame = sequence.frame(i);
    EXPECT_NEAR(frame.stamp, stamps[i], 1e-6);
    ASSERT_TRUE(frame.has_ground_truth);
    EXPECT_LT((frame.T_world_camera.matrix() - poses[i].matrix()).cwiseAbs().maxCoeff(), 1e-6);

    const DepthImage depth = sequence.loadDepth(i);
    EXPECT_EQ(depth.width, 640);
    EXPECT_EQ(depth.height, 480);
    EXPECT_EQ(depth.units_per_metre, kTumDepthUnitsPerMetre);
    ASSERT_EQ(depth.values.size(), written[i].values.size());
    size_t missing = 0;
    for (size_t k = 0; k < depth.values.size(); ++k) {
      // Millimetres become fifths of a millimetre exactly; 0 stays "no return".
      ASSERT_EQ(depth.values[k], 5 * written[i].values[k]) << "pixel " << k;
      missing += depth.values[k] == 0;
    }
    EXPECT_GT(missing, 0u);  // a Kinect frame has holes
    EXPECT_LT(missing, depth.values.size() / 2);

    const pcl::PointCloud<pcl::PointXYZ>::Ptr cloud = depthImageToCloud(depth, intrinsics);
    ASSERT_TRUE(cloud->isOrganized());
    ASSERT_EQ(cloud->width, 640u);
    for (int v = 0; v < 480; v += 37) {
      for (int u = 0; u < 640; u += 41) {
        const uint16_t value = depth.values[static_cast<size_t>(v) * 640 + u];
        const pcl::PointXYZ& p = cloud->at(u, v);
        if (value == 0) {
          EXPECT_TRUE(std::isnan(p.x) && std::isnan(p.y) && std::isnan(p.z));
          continue;
        }
        const double z = value / 5000.0;
        EXPECT_NEAR(p.z, z, 1e-6);
        EXPECT_NEAR(p.x, z * (u - intrinsics.cx) / intrinsics.fx, 1e-5);
        EXPECT_NEAR(p.y, z * (v - intrinsics.cy) / intrinsics.fy, 1e-5);
      }
    }
  }
  CameraIntrinsics wrong;
  wrong.width = 320;
  EXPECT_THROW(depthImageToCloud(sequence.loadDepth(0), wrong), std::invalid_argument);
}

TEST(TumRgbdSequence, GroundTruthIsInterpolatedAtEachDepthStamp) {
  TemporaryDirectory directory;
  writeText(directory.path() + "/depth.txt",
            "# depth maps\n1.00 depth/a.png\n1.05 depth/b.png\n  \n2.50 depth/c.png\n0.50 depth/d.png\n");
  // Quarter turn about z between 1.0 and 1.1 s; then a gap of more than 0.1 s.
  const double s = std::sqrt(0.5);
  writeText(directory.path() + "/groundtruth.txt",
            "# timestamp tx ty tz qx qy qz qw\n"
            "1.0 0 0 0 0 0 0 1\n"
            "1.1 1 2 3 0 0 " + std::to_string(s) + " " + std::to_string(s) + "\n"
            "3.0 0 0 0 0 0 0 1\n");
  const TumRgbdSequence sequence(directory.path(), 0.2);
  ASSERT_EQ(sequence.size(), 4u);
  EXPECT_EQ(sequence.frame(0).depth_path, directory.path() + "/depth/a.png");
  ASSERT_TRUE(sequence.frame(0).has_ground_truth);
  EXPECT_TRUE(sequence.frame(0).T_world_camera.isApprox(Eigen::Isometry3d::Identity()));
  ASSERT_TRUE(sequence.frame(1).has_ground_truth);
  const Eigen::Isometry3d& halfway = sequence.frame(1).T_world_camera;
  EXPECT_TRUE(halfway.translation().isApprox(Eigen::Vector3d(0.5, 1.0, 1.5), 1e-9));
  EXPECT_NEAR(Eigen::AngleAxisd(halfway.linear()).angle(), M_PI / 4, 1e-6);  // slerp
  EXPECT_FALSE(sequence.frame(2).has_ground_truth);  // 1.1 .. 3.0 is a longer gap than 0.2 s
  EXPECT_FALSE(sequence.frame(3).has_ground_truth);  // before the first pose
  EXPECT_THROW(sequence.loadDepth(0), std::runtime_error);  // no such image

  // Without groundtruth.txt the frames are still listed.
  std::filesystem::remove(directory.path() + "/groundtruth.txt");
  const TumRgbdSequence no_truth(directory.path());
  ASSERT_EQ(no_truth.size(), 4u);
  EXPECT_FALSE(no_truth.frame(0).has_ground_truth);
}

TEST(TumRgbdSequence, MalformedFilesNameTheLine) {
  TemporaryDirectory directory;
  EXPECT_THROW(TumRgbdSequence missing(directory.path()), std::runtime_error);
  writeText(directory.path() + "/depth.txt", "# comment\n1.0 depth/a.png\n2.0\n");
  const auto read = [&] { TumRgbdSequence sequence(directory.path()); };
  EXPECT_TRUE(test::throwsMentioning<std::runtime_error>(read, {"depth.txt:3"})) << "a line with one field";
  writeText(directory.path() + "/depth.txt", "1.0 depth/a.png\n");
  writeText(directory.path() + "/groundtruth.txt", "1.0 0 0 0 0 0 0 0\n");
  EXPECT_TRUE(test::throwsMentioning<std::runtime_error>(read, {"groundtruth.txt:1"})) << "a zero quaternion";
  writeText(directory.path() + "/groundtruth.txt", "1.0 0 0 x 0 0 0 1\n");
  EXPECT_THROW(TumRgbdSequence sequence(directory.path()), std::runtime_error);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
