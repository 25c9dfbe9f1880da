// The offline pipeline (encoder odometry -> ICP odometry -> EKF correction) on a run generated
// by the simulator's core: the ICP-updated pose must beat the encoders on the paper's
// uncalibrated platform, and a run must give one calibration sample per increment.
#include <gtest/gtest.h>

#include <cmath>

#include "wheelchair_nav/core/ekf_config_reader.hpp"
#include "wheelchair_nav/core/icp_config_reader.hpp"
#include "wheelchair_nav/core/encoder_odometry_config_reader.hpp"
#include "wheelchair_nav/core/offline_odometry.hpp"
#include "wheelchair_nav/core/platform_model.hpp"
#include "wheelchair_nav/core/simulated_kinect.hpp"
#include "wheelchair_nav/core/simulated_wheelchair.hpp"
#include "wheelchair_nav/core/triangle_mesh.hpp"
#include "wheelchair_nav/core/world.hpp"
#include "wheelchair_nav/core/yaml_param_reader.hpp"

namespace wheelchair_nav {
namespace {

std::string configPath(const std::string& name) { return std::string(WHEELCHAIR_NAV_SOURCE_DIR) + "/config/" + name; }

/// Drives 1 m, turns 90 deg to the left, drives 0.5 m (open loop), recording encoders and
/// truth at 100 Hz and the odometry Kinect at 30 Hz.
RecordedRun simulateRun(uint64_t seed) {
  const PlatformModel platform = loadPlatformYaml(configPath("platform_paper.yaml"));
  const World world = loadWorldYaml(WHEELCHAIR_NAV_SOURCE_DIR "/worlds/mocap_lab.yaml");
  const CameraMount& mount = platform.cameras.at(0);
  SimulatedKinect kinect(triangulateWorld(world), mount.intrinsics, mount.noise, mount.T_base_link, seed);
  SimulatedWheelchair chair(platform, Pose2D{}, seed);
  RecordedRun run;
  run.intrinsics = kinect.intrinsics();
  run.T_base_camera = kinect.baseToOptical();
  const double dt = 1.0 / 600.0;
  for (int step = 0; step < 600 * 10; ++step) {
    const double t = 1.0 + step * dt;
    if (step > 0) chair.step(t - dt, dt);
    if (step % 30 == 0) {  // 20 Hz commands
      const double s = t - 1.5;
      if (s < 0.0) chair.command(t, 0.0, 0.0);
      else if (s < 3.3) chair.command(t, 0.3, 0.0);
      else if (s < 6.6) chair.command(t, 0.0, 0.5);
      else if (s < 8.3) chair.command(t, 0.3, 0.0);
      else chair.command(t, 0.0, 0.0);
    }
    if (step % 6 == 0) {
      run.encoders.push_back({t, chair.leftTicks(), chair.rightTicks(), static_cast<uint32_t>(platform.ticks_per_revolution)});
      run.truth.push_back({t, chair.truePose()});
    }
    if (step % 20 == 0) {
      RecordedDepthFrame frame;
      frame.t = t;
      frame.depth.width = run.intrinsics.width;
      frame.depth.height = run.intrinsics.height;
      frame.depth.values = kinect.capture(chair.truePose());
      run.frames.push_back(std::move(frame));
    }
  }
  return run;
}

/// Rendered once for all tests (a few seconds).
const RecordedRun& sharedRun() {
  static const RecordedRun run = simulateRun(3);
  return run;
}

class OfflineOdometryTest : public ::testing::Test {
 protected:
  // The shipped configuration files, as the nodelets load them.
  EncoderOdometryConfig encoder_ = readEncoderOdometryConfig(YamlParamReader(configPath("encoder_odometry.yaml")));
  IcpConfig icp_ = readIcpConfig(YamlParamReader({configPath("icp_odometry.yaml"), configPath("icp_calibrated.yaml")}));
  IncrementEkfConfig ekf_ = readIncrementEkfConfig(YamlParamReader(configPath("ekf_correction.yaml")), nullptr,
                                                   configPath("covariances_calibrated.yaml"));
  const RecordedRun* run_ = &sharedRun();
};

TEST_F(OfflineOdometryTest, IcpUpdatedPoseBeatsTheEncodersOnThePaperPlatform) {
  const OfflineOdometryResult r = runOfflineOdometry(*run_, encoder_, icp_, ekf_);
  ASSERT_EQ(r.frames, static_cast<int>(run_->frames.size()));
  EXPECT_GE(r.registered, 0.9 * (r.frames - 1));
  const OfflineEvaluation e = evaluateOffline(*run_, r);
  std::cout << "encoder " << e.encoder.final_pos_err_m << " m " << e.encoder.heading_err_deg << " deg; ICP alone "
            << e.icp_only.final_pos_err_m << " m " << e.icp_only.heading_err_deg << " deg; ICP-updated "
            << e.fused.final_pos_err_m << " m " << e.fused.heading_err_deg << " deg\n";
  EXPECT_NEAR(e.encoder.distance_m, 1.5, 0.2);
  // The platform under-rotates by its wheelbase error (about 8 % of the 90 deg turn).
  EXPECT_GT(e.encoder.heading_err_deg, 3.0);
  EXPECT_LT(e.fused.heading_err_deg, e.encoder.heading_err_deg / 5.0);
  EXPECT_LT(e.fused.final_pos_err_m, e.encoder.final_pos_err_m / 3.0);
}

TEST_F(OfflineOdometryTest, GivesOneContiguousCalibrationSamplePerIncrement) {
  const OfflineOdometryResult r = runOfflineOdometry(*run_, encoder_, icp_, ekf_);
  ASSERT_EQ(r.samples.size() + 1, r.encoder.size());
  for (size_t k = 1; k < r.samples.size(); ++k) EXPECT_DOUBLE_EQ(r.samples[k].t0, r.samples[k - 1].t1);
  // Each encoder increment matches the encoder trajectory's relative motion.
  const Pose2D a = r.encoder[10].pose, b = r.encoder[11].pose;
  const Pose2D rel = a.inverse() * b;
  EXPECT_NEAR(r.samples[10].encoder[kIncX], rel.x, 1e-9);
  EXPECT_NEAR(r.samples[10].encoder[kIncYaw], rel.yaw, 1e-9);
}

TEST_F(OfflineOdometryTest, MaxFramesLimitsTheRun) {
  OfflineOdometryOptions options;
  options.max_frames = 20;
  const OfflineOdometryResult r = runOfflineOdometry(*run_, encoder_, icp_, ekf_, options);
  EXPECT_EQ(r.frames, 20);
  EXPECT_EQ(r.icp_ms.size(), 20u);
}

TEST(OfflineOdometry, RejectsARunWithoutFrames) {
  RecordedRun run;
  run.encoders.push_back({1.0, 0, 0, 4096});
  EXPECT_THROW(runOfflineOdometry(run, EncoderOdometryConfig{}, IcpConfig{}, IncrementEkfConfig{}), std::invalid_argument);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
