// The Kinect driver's watchdog: streaming, stall (an unplugged Kinect goes silent), loss and
// the throttled reconnects, the frame rate, and its config's validation.
#include <gtest/gtest.h>

#include <stdexcept>

#include "validation_expectations.hpp"
#include "wheelchair_nav/sensors/kinect_stream_watchdog.hpp"

using namespace wheelchair_nav;
using State = KinectStreamWatchdog::State;

namespace {
KinectWatchdogConfig config() {
  KinectWatchdogConfig c;
  c.frame_timeout = 1.0;
  c.reconnect_interval = 2.0;
  c.expected_rate = 30.0;
  return c;
}
}  // namespace

TEST(KinectStreamWatchdog, FirstAttemptAtOnceThenThrottled) {
  KinectStreamWatchdog w(config());
  EXPECT_EQ(w.state(), State::kClosed);
  EXPECT_TRUE(w.reconnectDue(0.0));
  w.closed(0.0, "no Kinect at device index 0");
  EXPECT_EQ(w.lastProblem(), "no Kinect at device index 0");
  EXPECT_FALSE(w.reconnectDue(1.9));
  EXPECT_TRUE(w.reconnectDue(2.0));
  EXPECT_EQ(w.losses(), 0u);  // never streamed: not a loss
  EXPECT_EQ(w.openAttempts(), 1u);
}

TEST(KinectStreamWatchdog, StreamingThenSilenceIsAStallThenALoss) {
  KinectStreamWatchdog w(config());
  w.opened(10.0);
  EXPECT_EQ(w.state(), State::kWaiting);
  EXPECT_FALSE(w.stalled(10.9));
  for (int k = 0; k <= 60; ++k) w.frame(10.1 + k / 30.0);
  EXPECT_EQ(w.state(), State::kStreaming);
  EXPECT_EQ(w.frames(), 61u);
  const double last = 10.1 + 2.0;
  EXPECT_NEAR(w.frameRate(last), 30.0, 0.5);
  EXPECT_FALSE(w.rateOff(last));
  EXPECT_FALSE(w.stalled(last + 0.9));
  EXPECT_TRUE(w.stalled(last + 1.1));
  EXPECT_NEAR(w.silence(last + 1.1), 1.1, 1e-9);
  w.closed(last + 1.1, "no depth frame for 1.0 s");
  EXPECT_EQ(w.state(), State::kClosed);
  EXPECT_EQ(w.losses(), 1u);
  EXPECT_FALSE(w.stalled(last + 5.0));  // closed: nothing to stall
  EXPECT_FALSE(w.reconnectDue(last + 2.0));
  EXPECT_TRUE(w.reconnectDue(last + 3.2));
  EXPECT_EQ(w.frameRate(last + 1.2), 0.0);
}

TEST(KinectStreamWatchdog, OpenedButNeverAFrameStalls) {
  KinectStreamWatchdog w(config());
  w.opened(0.0);
  EXPECT_FALSE(w.stalled(0.5));
  EXPECT_TRUE(w.stalled(1.5));
  w.closed(1.5, "opened but sends nothing");
  EXPECT_EQ(w.losses(), 0u);
  EXPECT_EQ(w.openAttempts(), 1u);
}

TEST(KinectStreamWatchdog, SlowFramesAreOffRate) {
  KinectStreamWatchdog w(config());
  w.opened(0.0);
  for (int k = 0; k < 20; ++k) w.frame(k / 15.0);  // 15 Hz: a saturated USB bus
  const double t = 19 / 15.0;
  EXPECT_NEAR(w.frameRate(t), 15.0, 0.5);
  EXPECT_TRUE(w.rateOff(t));
}

TEST(KinectStreamWatchdog, LateFrameAfterCloseIsIgnored) {
  KinectStreamWatchdog w(config());
  w.opened(0.0);
  w.frame(0.1);
  w.closed(0.2, "libfreenect reported a USB error");
  w.frame(0.25);
  EXPECT_EQ(w.state(), State::kClosed);
  EXPECT_EQ(w.frames(), 1u);
}

TEST(KinectWatchdogConfig, ValidateNamesTheKey) {
  EXPECT_EQ(config().validate(), "");
  const auto negative_rate = [](KinectWatchdogConfig& c) { c.expected_rate = -30.0; };
  test::expectProblemsName(config(), test::KeyAt::kStart, {
      {"frame_timeout:", [](auto& c) { c.frame_timeout = 0.05; }},  // shorter than two frame periods at 30 Hz
      {"reconnect_interval:", [](auto& c) { c.reconnect_interval = 0.0; }},
      {"expected_rate:", negative_rate},
  });
  EXPECT_THROW(KinectStreamWatchdog{test::edited(config(), negative_rate)}, std::invalid_argument);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
