// The simulator's faults applied: the clock jumps and pauses, the withheld extrinsics, what the
// encoders report (stuck wheel, jumps, swapped readings) and what a depth frame shows.
#include <gtest/gtest.h>

#include "wheelchair_nav/simulation/fault_injector.hpp"

namespace wheelchair_nav {
namespace {

constexpr double kStart = 1.0;

FaultInjector injector(const std::vector<std::string>& specs, double glitch_time = -1.0) {
  std::vector<Fault> faults;
  for (const std::string& spec : specs) faults.push_back(parseFault(spec));
  return FaultInjector(FaultSchedule(faults), kStart, glitch_time, 1000);
}

TEST(FaultInjector, NoFaultsChangeNothing) {
  FaultInjector f = injector({});
  const FaultInjector::StepEvents e = f.beginStep(kStart + 3.0, 3.0);
  EXPECT_FALSE(e.clock_jumped_back || e.release_extrinsics);
  EXPECT_EQ(e.pause_wall_s, 0.0);
  EXPECT_FALSE(f.extrinsicsWithheld());
  EXPECT_FALSE(f.encodersDropped(3.0));
  f.trackLeftWheel(500, 3.0);
  const SimulatedEncoderReading r = f.encoderReading(4.0, 500, 700, kStart + 3.0, 3.0);
  EXPECT_EQ(r.left_ticks, 500);
  EXPECT_EQ(r.right_ticks, 700);
  EXPECT_EQ(f.encoderSendOrder(r, 3.0).size(), 1u);
  const DepthFrameFaults d = f.depthFrame(4.0, 3.0, true, false);
  EXPECT_EQ(d.content, DepthFrameFaults::Content::kRendered);
  EXPECT_FALSE(d.zeroed || d.wrong_frame || d.restamped);
}

TEST(FaultInjector, ClockBackTenSecondsButNeverBeforeTheStart) {
  FaultInjector f = injector({"clock_back:4:0", "clock_back:20:0"});
  EXPECT_FALSE(f.beginStep(kStart + 3.0, 3.0).clock_jumped_back);
  EXPECT_TRUE(f.beginStep(kStart + 4.0, 4.0).clock_jumped_back);
  EXPECT_DOUBLE_EQ(f.clockOffset(), -4.0);  // only back to the start
  EXPECT_FALSE(f.beginStep(kStart + 5.0, 5.0).clock_jumped_back);  // a single event
  EXPECT_TRUE(f.beginStep(kStart + 20.0, 20.0).clock_jumped_back);
  EXPECT_DOUBLE_EQ(f.clockOffset(), -14.0);  // 16 s after the start: a full 10 s back
}

TEST(FaultInjector, PauseOnceForItsDuration) {
  FaultInjector f = injector({"clock_pause:2:3.5"});
  EXPECT_EQ(f.beginStep(kStart + 1.0, 1.0).pause_wall_s, 0.0);
  EXPECT_DOUBLE_EQ(f.beginStep(kStart + 2.0, 2.0).pause_wall_s, 3.5);
  EXPECT_EQ(f.beginStep(kStart + 2.1, 2.1).pause_wall_s, 0.0);
}

TEST(FaultInjector, LateExtrinsicsReleasedWhenTheFaultEnds) {
  FaultInjector f = injector({"extrinsic_late:0:2"});
  EXPECT_TRUE(f.extrinsicsWithheld());
  EXPECT_FALSE(f.beginStep(kStart + 1.0, 1.0).release_extrinsics);
  EXPECT_TRUE(f.extrinsicsWithheld());
  EXPECT_TRUE(f.beginStep(kStart + 2.0, 2.0).release_extrinsics);
  EXPECT_FALSE(f.extrinsicsWithheld());
  EXPECT_FALSE(f.beginStep(kStart + 3.0, 3.0).release_extrinsics);  // once
}

TEST(FaultInjector, StuckLeftWheelLosesTheTicksOfItsSteps) {
  FaultInjector f = injector({"encoder_stuck_wheel:1:1"});
  f.trackLeftWheel(100, 0.5);
  f.trackLeftWheel(200, 1.0);  // stuck: these 100 ticks are lost
  f.trackLeftWheel(300, 1.5);  // and these
  f.trackLeftWheel(400, 2.0);  // counting again
  EXPECT_EQ(f.encoderReading(3.0, 400, 400, kStart + 2.0, 2.0).left_ticks, 200);
  EXPECT_EQ(f.encoderReading(3.0, 400, 400, kStart + 2.0, 2.0).right_ticks, 400);
}

TEST(FaultInjector, GlitchAndJumpOnceEach) {
  FaultInjector f = injector({"encoder_jump:5:0"}, 2.0);
  EXPECT_EQ(f.encoderReading(1.0, 0, 0, kStart + 1.9, 1.9).left_ticks, 0);
  EXPECT_EQ(f.encoderReading(1.0, 0, 0, kStart + 2.0, 2.0).left_ticks, 1000);  // glitch_time
  EXPECT_EQ(f.encoderReading(1.0, 0, 0, kStart + 2.1, 2.1).left_ticks, 0);
  EXPECT_EQ(f.encoderReading(1.0, 0, 0, kStart + 5.0, 5.0).left_ticks, 1000);  // encoder_jump
  EXPECT_EQ(f.encoderReading(1.0, 0, 0, kStart + 5.1, 5.1).left_ticks, 0);
  EXPECT_TRUE(injector({"encoder_dropout:1:2"}).encodersDropped(2.5));
  EXPECT_FALSE(injector({"encoder_dropout:1:2"}).encodersDropped(3.0));
}

TEST(FaultInjector, OutOfOrderSwapsPairs) {
  FaultInjector f = injector({"encoder_out_of_order:1:1"});
  const SimulatedEncoderReading a{1.0, 1, 1}, b{2.0, 2, 2}, c{3.0, 3, 3}, d{4.0, 4, 4};
  EXPECT_TRUE(f.encoderSendOrder(a, 1.1).empty());  // held
  const std::vector<SimulatedEncoderReading> ba = f.encoderSendOrder(b, 1.2);
  ASSERT_EQ(ba.size(), 2u);
  EXPECT_EQ(ba[0].stamp, 2.0);
  EXPECT_EQ(ba[1].stamp, 1.0);
  EXPECT_TRUE(f.encoderSendOrder(c, 1.9).empty());
  const std::vector<SimulatedEncoderReading> dc = f.encoderSendOrder(d, 2.5);  // over: the held one still goes
  ASSERT_EQ(dc.size(), 2u);
  EXPECT_EQ(dc[0].stamp, 4.0);
  EXPECT_EQ(dc[1].stamp, 3.0);
  EXPECT_EQ(f.encoderSendOrder(a, 2.6).size(), 1u);
}

TEST(FaultInjector, EncoderFutureStampStampsReadingsAhead) {
  FaultInjector f = injector({"encoder_future_stamp:1:2"});
  EXPECT_EQ(f.encoderReading(10.5, 0, 0, kStart + 0.5, 0.5).stamp, 10.5);
  EXPECT_EQ(f.encoderReading(11.5, 0, 0, kStart + 1.5, 1.5).stamp, 16.5);  // 5 s ahead
  EXPECT_EQ(f.encoderReading(13.5, 0, 0, kStart + 3.5, 3.5).stamp, 13.5);
  EXPECT_EQ(f.encoderReading(14.0, 0, 0, kStart + 4.0, 4.0, true).stamp, 19.0);  // the switch
}

TEST(FaultInjector, ObstacleCameraBlindHitsTheObstacleKinectAlone) {
  const FaultInjector f = injector({"obstacle_camera_blind:1:2"});
  EXPECT_FALSE(f.cameraBlind("obstacle_camera", 0.5));
  EXPECT_TRUE(f.cameraBlind("obstacle_camera", 1.5));
  EXPECT_FALSE(f.cameraBlind("odom_camera", 1.5));
  EXPECT_FALSE(f.cameraBlind("obstacle_camera", 3.5));
}

TEST(FaultInjector, DepthFrameFaults) {
  using Content = DepthFrameFaults::Content;
  EXPECT_EQ(injector({"depth_frozen:0:5"}).depthFrame(2.0, 1.0, true, false).content, Content::kFrozen);
  // Frozen before any frame: the rendered one (there is nothing to repeat).
  EXPECT_EQ(injector({"depth_frozen:0:5"}).depthFrame(2.0, 1.0, false, false).content, Content::kRendered);
  EXPECT_EQ(injector({"depth_nan:0:5"}).depthFrame(2.0, 1.0, true, false).content, Content::kNan);
  EXPECT_EQ(injector({"depth_empty:0:5"}).depthFrame(2.0, 1.0, true, false).content, Content::kEmpty);
  EXPECT_TRUE(injector({"depth_dropout:0:5"}).depthFrame(2.0, 1.0, true, false).zeroed);
  EXPECT_TRUE(injector({}).depthFrame(2.0, 1.0, true, true).zeroed);  // the service
  EXPECT_TRUE(injector({"depth_wrong_frame:0:5"}).depthFrame(2.0, 1.0, true, false).wrong_frame);
  const DepthFrameFaults future = injector({"depth_future_stamp:0:5"}).depthFrame(40.0, 1.0, true, false);
  EXPECT_TRUE(future.restamped);
  EXPECT_DOUBLE_EQ(future.stamp, 45.0);
  EXPECT_DOUBLE_EQ(injector({"depth_past_stamp:0:5"}).depthFrame(40.0, 1.0, true, false).stamp, 10.0);
  EXPECT_DOUBLE_EQ(injector({"depth_past_stamp:0:5"}).depthFrame(20.0, 1.0, true, false).stamp, 0.001);
  EXPECT_EQ(injector({"depth_nan:0:5"}).depthFrame(2.0, 5.0, true, false).content, Content::kRendered);  // over
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
