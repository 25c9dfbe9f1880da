// Closed-loop check of the simulated platform without ROS: the paper profile, driven around
// a 2 x 2 m square by the encoder-only controller on encoder odometry, must drift like the
// paper's uncalibrated wheelchair (8-12 % of distance, 6-9 % of rotation per loop, median
// over seeds 1-5, each direction), and a perfect platform must barely drift.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "wheelchair_nav/localization/encoder/encoder_odometry.hpp"
#include "wheelchair_nav/simulation/platform_model.hpp"
#include "wheelchair_nav/control/rotate_translate_controller.hpp"
#include "wheelchair_nav/simulation/simulated_wheelchair.hpp"
#include "wheelchair_nav/evaluation/trajectory_metrics.hpp"

namespace wheelchair_nav {
namespace {

std::string configPath(const std::string& name) { return std::string(WHEELCHAIR_NAV_SOURCE_DIR) + "/config/" + name; }

TrajectoryErrors driveSquare(const PlatformModel& platform, uint64_t seed, bool clockwise, int loops = 1) {
  SimulatedWheelchair chair(platform, Pose2D{}, seed);
  EncoderOdometryConfig odo_cfg;
  odo_cfg.wheel_radius_m = platform.wheel_radius_m;
  odo_cfg.wheelbase_m = platform.wheelbase_m;
  EncoderOdometry odometry(odo_cfg);
  RotateTranslateController controller{RotateTranslateConfig{}};
  const double s = clockwise ? -2.0 : 2.0;
  std::vector<Waypoint> wps;
  for (int l = 0; l < loops; ++l) {
    wps.push_back({2.0, 0.0, std::nullopt});
    wps.push_back({2.0, s, std::nullopt});
    wps.push_back({0.0, s, std::nullopt});
    wps.push_back({0.0, 0.0, std::nullopt});
  }
  wps.back().yaw = 0.0;
  controller.setWaypoints(wps);

  std::vector<StampedPose2D> truth, estimate;
  const double dt = 1.0 / 600.0;
  double done_at = -1.0;
  for (int step = 0; step < 600 * 400; ++step) {
    const double t = 1.0 + step * dt;
    if (step > 0) chair.step(t - dt, dt);
    if (step % 6 == 0) {
      odometry.update(t, chair.leftTicks(), chair.rightTicks(), platform.ticks_per_revolution);
      estimate.push_back({t, odometry.pose()});
    }
    if (step % 5 == 0) truth.push_back({t, chair.truePose()});
    if (step % 30 == 0 && step > 600) {  // 20 Hz control after 1 s at rest
      const VelocityCommand cmd = controller.update(odometry.pose(), 0.05);
      chair.command(t, cmd.linear, cmd.angular);
      if (controller.phase() == ControllerPhase::kDone && done_at < 0) done_at = t;
    }
    if (done_at > 0 && t > done_at + 2.0) break;
  }
  EXPECT_GT(done_at, 0.0) << "the square was not completed";
  return evaluateTrajectory(truth, estimate).errors;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TEST(SquareLoopDrift, PaperPlatformDriftsLikeThePaperInBothDirections) {
  const PlatformModel platform = loadPlatformYaml(configPath("platform_paper.yaml"));
  for (const bool cw : {false, true}) {
    std::vector<double> pos, heading;
    for (uint64_t seed = 1; seed <= 5; ++seed) {
      const TrajectoryErrors e = driveSquare(platform, seed, cw);
      std::cout << (cw ? "CW " : "CCW") << " seed " << seed << ": " << e.final_pos_err_m << " m = " << e.pos_err_pct
                << " % of " << e.distance_m << " m, " << e.heading_err_deg << " deg = " << e.heading_err_pct
                << " % of " << e.rotation_deg << " deg\n";
      pos.push_back(e.pos_err_pct);
      heading.push_back(e.heading_err_pct);
      EXPECT_NEAR(e.distance_m, 8.0, 0.3);
      EXPECT_NEAR(e.rotation_deg, 360.0, 40.0);
    }
    EXPECT_GE(median(pos), 8.0) << (cw ? "CW" : "CCW");
    EXPECT_LE(median(pos), 12.0) << (cw ? "CW" : "CCW");
    EXPECT_GE(median(heading), 6.0) << (cw ? "CW" : "CCW");
    EXPECT_LE(median(heading), 9.0) << (cw ? "CW" : "CCW");
  }
}

TEST(SquareLoopDrift, IdealPlatformBarelyDrifts) {
  const PlatformModel platform = loadPlatformYaml(configPath("platform_ideal.yaml"));
  const TrajectoryErrors e = driveSquare(platform, 1, false);
  EXPECT_LT(e.final_pos_err_m, 0.02);
  EXPECT_LT(e.heading_err_deg, 0.5);
}

TEST(SquareLoopDrift, SameSeedSameRun) {
  const PlatformModel platform = loadPlatformYaml(configPath("platform_paper.yaml"));
  const TrajectoryErrors a = driveSquare(platform, 3, true), b = driveSquare(platform, 3, true);
  EXPECT_DOUBLE_EQ(a.final_pos_err_m, b.final_pos_err_m);
  EXPECT_DOUBLE_EQ(a.heading_err_deg, b.heading_err_deg);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
