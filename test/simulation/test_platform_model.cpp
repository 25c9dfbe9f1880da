// Platform profiles: the shipped ones load, bad ones fail naming the key, and the simulated
// chair's systematic errors act as the UMBmark error types say.
#include <gtest/gtest.h>

#include <cmath>

#include "wheelchair_nav/simulation/platform_model.hpp"
#include "wheelchair_nav/simulation/simulated_wheelchair.hpp"

namespace wheelchair_nav {
namespace {

std::string configPath(const std::string& name) { return std::string(WHEELCHAIR_NAV_SOURCE_DIR) + "/config/" + name; }

void expectErrorMentions(const std::string& yaml, const std::string& word) {
  try {
    parsePlatformYaml(yaml, "test.yaml");
    FAIL() << "accepted: " << yaml;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test.yaml"), std::string::npos) << e.what();
  }
}

TEST(PlatformYaml, ShippedProfilesLoad) {
  const PlatformModel paper = loadPlatformYaml(configPath("platform_paper.yaml"));
  EXPECT_GT(paper.wheelbase_scale, 1.0);
  ASSERT_EQ(paper.cameras.size(), 2u);
  EXPECT_EQ(paper.cameras[0].name, "odom_camera");
  EXPECT_EQ(paper.cameras[1].name, "obstacle_camera");
  EXPECT_EQ(paper.cameras[0].intrinsics.width, 640);
  const PlatformModel ideal = loadPlatformYaml(configPath("platform_ideal.yaml"));
  EXPECT_DOUBLE_EQ(ideal.wheelbase_scale, 1.0);
}

TEST(PlatformYaml, BadValuesNameTheKey) {
  expectErrorMentions("wheelbase: -0.5\n", "wheelbase");
  expectErrorMentions("wheel_radius: abc\n", "wheel_radius");
  expectErrorMentions("wheelbase_skale: 1.0\n", "wheelbase_skale");
  expectErrorMentions("max_linear_velocity: .nan\n", "max_linear_velocity");
  expectErrorMentions("cameras: [cam]\n", "cam");
  expectErrorMentions("cameras: [cam]\ncam: {xyz: [1, 2]}\n", "cam.xyz");
  expectErrorMentions("ticks_per_revolution: 10.5\n", "ticks_per_revolution");
  EXPECT_THROW(loadPlatformYaml("/nonexistent/platform.yaml"), std::runtime_error);
}

Pose2D driveFor(const PlatformModel& m, double v, double w, double seconds) {
  SimulatedWheelchair chair(m, Pose2D{}, 1);
  const double dt = 1.0 / 600.0;
  for (int i = 0; i < seconds * 600; ++i) {
    chair.command(i * dt, v, w);
    chair.step(i * dt, dt);
  }
  return chair.truePose();
}

TEST(SimulatedWheelchair, WheelbaseErrorMakesItTurnLessThanCommanded) {
  PlatformModel m;
  const double ideal = driveFor(m, 0.0, 0.5, 4.0).yaw;
  m.wheelbase_scale = 1.1;
  const double wider = driveFor(m, 0.0, 0.5, 4.0).yaw;
  EXPECT_NEAR(wider / ideal, 1.0 / 1.1, 1e-3);
}

TEST(SimulatedWheelchair, UnequalRadiiCurveAStraightRun) {
  PlatformModel m;
  m.right_radius_scale = 1.01;
  const Pose2D p = driveFor(m, 0.3, 0.0, 10.0);
  EXPECT_GT(p.yaw, 0.0);  // bigger right wheel: curves left
  EXPECT_GT(p.y, 0.0);
}

TEST(SimulatedWheelchair, DeadbandLagAndWatchdog) {
  PlatformModel m;
  EXPECT_DOUBLE_EQ(driveFor(m, 0.01, 0.0, 2.0).x, 0.0);  // below the deadband
  SimulatedWheelchair chair(m, Pose2D{}, 1);
  const double dt = 1.0 / 600.0;
  chair.command(0.0, 0.3, 0.0);
  for (int i = 0; i < 60; ++i) chair.step(i * dt, dt);
  EXPECT_GT(chair.linearVelocity(), 0.0);
  EXPECT_LT(chair.linearVelocity(), 0.3);  // lag + acceleration limit
  for (int i = 60; i < 600 * 3; ++i) chair.step(i * dt, dt);  // no new command for > timeout
  EXPECT_NEAR(chair.linearVelocity(), 0.0, 1e-6);
}

TEST(SimulatedWheelchair, EncodersCountWheelRotation) {
  PlatformModel m;
  SimulatedWheelchair chair(m, Pose2D{}, 1);
  const double dt = 1.0 / 600.0;
  for (int i = 0; i < 600 * 5; ++i) {
    chair.command(i * dt, 0.2, 0.0);
    chair.step(i * dt, dt);
  }
  const double metres = chair.leftTicks() * 2.0 * M_PI * m.wheel_radius_m / m.ticks_per_revolution;
  EXPECT_NEAR(metres, chair.truePose().x, 2e-3);
  EXPECT_EQ(chair.leftTicks(), chair.rightTicks());
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
