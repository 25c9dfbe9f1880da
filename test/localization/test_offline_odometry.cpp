// The offline pipeline (encoder odometry -> ICP odometry -> EKF correction) on a run generated
// by the simulator's core: the ICP-updated pose must beat the encoders on the paper's
// uncalibrated platform, and a run must give one calibration sample per increment. With the
// self-calibration on, the run learns the platform's wrong wheelbase without ground truth, as
// the motion-capture fit of the same estimator does from the true increments.
#include <gtest/gtest.h>

#include <cmath>

#include "wheelchair_nav/localization/fusion/ekf_config_reader.hpp"
#include "wheelchair_nav/localization/icp/icp_config_reader.hpp"
#include "wheelchair_nav/localization/encoder/encoder_odometry_config_reader.hpp"
#include "wheelchair_nav/localization/offline_odometry.hpp"
#include "wheelchair_nav/simulation/platform_model.hpp"
#include "wheelchair_nav/simulation/simulated_kinect.hpp"
#include "wheelchair_nav/simulation/simulated_wheelchair.hpp"
#include "wheelchair_nav/simulation/triangle_mesh.hpp"
#include "wheelchair_nav/simulation/world.hpp"
#include "wheelchair_nav/common/yaml_param_reader.hpp"

namespace wheelchair_nav {
namespace {

std::string configPath(const std::string& name) { return std::string(WHEELCHAIR_NAV_SOURCE_DIR) + "/config/" + name; }

/// Drives 1 m, turns to the left for turn_s (3.3 s: 90 deg), drives 0.5 m (open loop),
/// recording encoders and truth at 100 Hz and the odometry Kinect at 30 Hz.
RecordedRun simulateRun(uint64_t seed, double turn_s = 3.3, const std::string& platform_file = "platform_paper.yaml") {
  const PlatformModel platform = loadPlatformYaml(configPath(platform_file));
  const World world = loadWorldYaml(WHEELCHAIR_NAV_SOURCE_DIR "/worlds/mocap_lab.yaml");
  const CameraMount& mount = platform.cameras.at(0);
  SimulatedKinect kinect(triangulateWorld(world), mount.intrinsics, mount.noise, mount.T_base_link, seed);
  SimulatedWheelchair chair(platform, Pose2D{}, seed);
  RecordedRun run;
  run.intrinsics = kinect.intrinsics();
  run.T_base_camera = kinect.baseToOptical();
  const double dt = 1.0 / 600.0;
  const double duration_s = 10.0 + (turn_s - 3.3);
  for (int step = 0; step < static_cast<int>(600 * duration_s); ++step) {
    const double t = 1.0 + step * dt;
    if (step > 0) chair.step(t - dt, dt);
    if (step % 30 == 0) {  // 20 Hz commands
      const double s = t - 1.5;
      if (s < 0.0) chair.command(t, 0.0, 0.0);
      else if (s < 3.3) chair.command(t, 0.3, 0.0);
      else if (s < 3.3 + turn_s) chair.command(t, 0.0, 0.5);
      else if (s < 5.0 + turn_s) chair.command(t, 0.3, 0.0);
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

/// The opposite_bias platform (11 % wheelbase error) with a turn of about 1.1 revolutions on
/// the spot: enough turning for the self-calibration.
const RecordedRun& turningRun() {
  static const RecordedRun run = simulateRun(5, 15.0, "platform_opposite_bias.yaml");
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
  ASSERT_EQ(r.frames, static_cast<int>(run_->frames.size()));  // none refused as frozen: real frames differ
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

TEST_F(OfflineOdometryTest, AFrozenCameraIsRefusedAsOnline) {
  // A third of a second of the drive (frames 61-70 of 300) repeats frame 60, as a camera that
  // keeps sending its last frame: registered, they would say "standing still" with confidence.
  RecordedRun frozen = *run_;
  for (size_t k = 61; k <= 70; ++k) frozen.frames.at(k).depth = frozen.frames.at(60).depth;
  const OfflineOdometryResult r = runOfflineOdometry(frozen, encoder_, icp_, ekf_);
  EXPECT_EQ(r.frozen_frames, 10);
  EXPECT_EQ(r.frames, static_cast<int>(frozen.frames.size()) - 10);
  for (const OfflineStepTrace& step : r.steps)
    EXPECT_FALSE(step.t1 > frozen.frames[60].t && step.t1 <= frozen.frames[70].t) << "an increment ends on a frozen frame";
  const OfflineEvaluation e = evaluateOffline(frozen, r);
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

/// A platform's true geometry (what the software is never told).
EncoderCalibration platformTruth(const std::string& platform_file) {
  const PlatformModel platform = loadPlatformYaml(configPath(platform_file));
  EncoderCalibration c;
  c.wheelbase_scale = platform.wheelbase_scale;
  c.left_radius_scale = platform.left_radius_scale;
  c.right_radius_scale = platform.right_radius_scale;
  return c;
}

TEST_F(OfflineOdometryTest, WithoutLearningReportsNoCalibration) {
  OfflineOdometryOptions options;
  options.max_frames = 20;
  const OfflineOdometryResult r = runOfflineOdometry(*run_, encoder_, icp_, ekf_, options);
  EXPECT_FALSE(r.self_calibration.has_value());
  EXPECT_EQ(r.self_calibration_stats.taken, 0u);
}

TEST_F(OfflineOdometryTest, SelfCalibrationLearnsTheWrongWheelbaseWithoutGroundTruth) {
  const EncoderCalibration truth = platformTruth("platform_opposite_bias.yaml");
  ASSERT_GT(truth.wheelbase_scale, 1.1);  // the wheelbase the encoders are told is 11 % short
  RecordedRun blind = turningRun();
  blind.truth.clear();  // the learning must not need it
  OfflineOdometryOptions options;
  options.encoder_model.self_calibrate = true;
  options.encoder_model.odometry = encoder_.calibration;
  options.encoder_model.learning.nominal_wheelbase_m = encoder_.wheelbase_m;
  const OfflineOdometryResult r = runOfflineOdometry(blind, encoder_, icp_, ekf_, options);
  const OfflineSelfCalibrationStats& st = r.self_calibration_stats;
  std::cout << "learned: wheelbase scale " << st.estimate.wheelbase_scale << " +- " << st.estimate.wheelbase_scale_sigma
            << ", radius ratio " << st.estimate.radiusRatio() << " +- " << st.estimate.radius_ratio_sigma
            << ", distance scale " << st.estimate.distanceScale() << (st.distance_fitted ? "" : " (assumed)") << "; "
            << st.observations << " turn / " << st.distance_observations << " distance observations, " << st.outliers
            << " outliers, " << st.turning_rad << " rad turning\n";
  for (const auto& [why, count] : st.refusals) std::cout << "  not learned from: " << why << " x" << count << "\n";
  EXPECT_TRUE(r.samples.empty());  // no truth: no calibration samples
  ASSERT_TRUE(r.self_calibration.has_value());
  EXPECT_TRUE(st.converged);
  EXPECT_GT(st.observations, 50u);
  EXPECT_GT(st.turning_rad, 1.0);
  // The turn seen fixes the wheelbase to a percent.
  EXPECT_NEAR(r.self_calibration->wheelbase_scale, truth.wheelbase_scale, 0.01 * truth.wheelbase_scale);
  EXPECT_GT(r.self_calibration->wheelbase_scale_sigma, 0.0);
  EXPECT_NEAR(r.self_calibration->radiusRatio(), truth.radiusRatio(), 0.01);
}

TEST_F(OfflineOdometryTest, TruthFitRecoversThePlatformGeometry) {
  const OfflineOdometryResult r = runOfflineOdometry(*run_, encoder_, icp_, ekf_);
  ASSERT_GT(r.samples.size(), 100u);
  EncoderSelfCalibrationConfig config;
  config.nominal_wheelbase_m = encoder_.wheelbase_m;
  config.min_straight_m = 1.0;  // the run drives 1.5 m straight
  const OfflineSelfCalibrationStats st = selfCalibrationStats(fitCalibrationToTruth(r.samples, config, encoder_.calibration));
  const EncoderCalibration truth = platformTruth("platform_paper.yaml");
  std::cout << "truth fit: wheelbase scale " << st.estimate.wheelbase_scale << " +- " << st.estimate.wheelbase_scale_sigma
            << ", radius ratio " << st.estimate.radiusRatio() << " +- " << st.estimate.radius_ratio_sigma
            << ", distance scale " << st.estimate.distanceScale() << " +- " << st.estimate.distance_scale_sigma << "\n";
  ASSERT_TRUE(st.converged);
  EXPECT_TRUE(st.distance_fitted);
  EXPECT_EQ(st.outliers, 0u);
  // Not exactly the platform's: the casters' bias at every turn onset is in the true turns.
  EXPECT_NEAR(st.estimate.wheelbase_scale, truth.wheelbase_scale, 0.01 * truth.wheelbase_scale);
  EXPECT_NEAR(st.estimate.distanceScale(), truth.distanceScale(), 0.01);
  EXPECT_NEAR(st.estimate.radiusRatio(), truth.radiusRatio(), 0.005);
}

TEST_F(OfflineOdometryTest, TruthFitOfAPerfectChairIsNominal) {
  // Synthetic samples: encoder == truth, 0.3 m/s straight then 0.5 rad/s on the spot, 30 Hz.
  std::vector<CalibrationSample> samples;
  double t = 0.0;
  const double dt = 1.0 / 30.0;
  for (int k = 0; k < 600; ++k, t += dt) {
    CalibrationSample s;
    s.t0 = t;
    s.t1 = t + dt;
    if (k % 200 < 120) s.encoder[kIncX] = 0.3 * dt;
    else s.encoder[kIncYaw] = 0.5 * dt;
    s.truth = s.encoder;
    samples.push_back(s);
  }
  EncoderSelfCalibrationConfig config;
  const EncoderSelfCalibration fit = fitCalibrationToTruth(samples, config);
  ASSERT_TRUE(fit.converged());
  EXPECT_TRUE(fit.distanceFitted());
  EXPECT_NEAR(fit.estimate().wheelbase_scale, 1.0, 1e-6);
  EXPECT_NEAR(fit.estimate().radiusRatio(), 1.0, 1e-6);
  EXPECT_NEAR(fit.estimate().distanceScale(), 1.0, 1e-6);
}

TEST_F(OfflineOdometryTest, SelfCalibrationRejectsAModelTheOdometryDoesNotUse) {
  OfflineOdometryOptions options;
  options.encoder_model.self_calibrate = true;
  options.encoder_model.learning.nominal_wheelbase_m = encoder_.wheelbase_m;
  options.encoder_model.odometry.wheelbase_scale = 1.05;  // the odometry integrates with 1.0
  EXPECT_THROW(runOfflineOdometry(*run_, encoder_, icp_, ekf_, options), std::invalid_argument);
  options.encoder_model.odometry = encoder_.calibration;
  options.encoder_model.learning.nominal_wheelbase_m = encoder_.wheelbase_m + 0.01;
  EXPECT_THROW(runOfflineOdometry(*run_, encoder_, icp_, ekf_, options), std::invalid_argument);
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
