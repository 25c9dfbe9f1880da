// CallbackGuard: a callback that throws (a std::exception or anything else) is caught, counted
// and named ("<callback> failed: what"); a service-style callback answers false; one that does
// not throw runs as before (issue 22, finding 4: an exception escaping a callback ends the
// nodelet manager and every nodelet in it).
#include <gtest/gtest.h>

#include <stdexcept>

#include "wheelchair_nav/ros/common/guarded_callback.hpp"

namespace wheelchair_nav {
namespace {

TEST(CallbackGuard, CatchesCountsAndNamesTheFailure) {
  const CallbackGuard guard("test_nodelet");
  auto throwing = guard.wrap("camera_info", [](int v) {
    if (v < 0) throw std::invalid_argument("focal lengths must be > 0, got nan");
  });
  EXPECT_NO_THROW(throwing(1));
  EXPECT_EQ(guard.failures().count(), 0u);
  EXPECT_NO_THROW(throwing(-1));
  EXPECT_NO_THROW(throwing(-1));
  EXPECT_EQ(guard.failures().count(), 2u);
  EXPECT_EQ(guard.failures().last(), "camera_info failed: focal lengths must be > 0, got nan");

  auto unknown = guard.wrap("timer", [] { throw 42; });
  EXPECT_NO_THROW(unknown());
  EXPECT_EQ(guard.failures().count(), 3u);
  EXPECT_NE(guard.failures().last().find("timer failed"), std::string::npos);
}

TEST(CallbackGuard, AServiceThatThrowsAnswersFalse) {
  const CallbackGuard guard("test_nodelet");
  auto service = guard.wrap("save_map service", [](int& request, int& response) {
    if (request == 0) throw std::runtime_error("disk full");
    response = request;
    return true;
  });
  int request = 3, response = 0;
  EXPECT_TRUE(service(request, response));
  EXPECT_EQ(response, 3);
  request = 0;
  EXPECT_FALSE(service(request, response));
  EXPECT_EQ(guard.failures().last(), "save_map service failed: disk full");
}

TEST(CallbackGuard, ReportsTheLastFailureInDiagnostics) {
  const CallbackGuard guard("test_nodelet");
  diagnostic_updater::DiagnosticStatusWrapper ok;
  guard.failures().report(ok);
  EXPECT_EQ(ok.level, diagnostic_msgs::DiagnosticStatus::OK);
  guard.wrap("points", [] { throw std::out_of_range("index 7"); })();
  diagnostic_updater::DiagnosticStatusWrapper failed;
  guard.failures().report(failed);
  EXPECT_EQ(failed.level, diagnostic_msgs::DiagnosticStatus::ERROR);
  EXPECT_EQ(failed.message, "points failed: index 7");
}

TEST(CallbackGuard, RunsTheFailureActionAfterAFailureOnly) {
  const CallbackGuard guard("test_nodelet");
  int stops = 0;
  auto control = guard.wrap("control", [](bool fail) { if (fail) throw std::runtime_error("NaN pose"); },
                            [&stops] { ++stops; });
  control(false);
  EXPECT_EQ(stops, 0);
  control(true);
  EXPECT_EQ(stops, 1) << "a failed control step sent no stop";
  auto failing_stop = guard.wrap("control", [] { throw std::runtime_error("a"); }, [] { throw std::runtime_error("b"); });
  EXPECT_NO_THROW(failing_stop());
  EXPECT_EQ(guard.failures().last(), "control (after a failure) failed: b");
}

TEST(CallbackGuard, WrappersOutliveTheGuard) {
  std::function<void()> wrapped;
  {
    const CallbackGuard guard("test_nodelet");
    wrapped = guard.wrap("late", [] { throw std::runtime_error("after the guard"); });
  }
  EXPECT_NO_THROW(wrapped());
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
