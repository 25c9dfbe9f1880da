#include <gtest/gtest.h>

#include <stdexcept>

#include "wheelchair_nav/simulation/fault_schedule.hpp"

namespace wheelchair_nav {
namespace {

TEST(FaultSchedule, ParsesSpecsAndNamesTheBadOnes) {
  const Fault f = parseFault("depth_frozen:12.5:3");
  EXPECT_EQ(f.type, FaultType::kDepthFrozen);
  EXPECT_DOUBLE_EQ(f.start, 12.5);
  EXPECT_DOUBLE_EQ(f.duration, 3.0);
  for (const std::string& name : faultTypeNames()) EXPECT_EQ(toString(parseFault(name + ":1:1").type), name);
  for (const char* bad : {"depth_frozen", "depth_frozen:1", "nope:1:2", "depth_frozen:x:2", "depth_frozen:1:-2",
                          "depth_frozen:1:2:3", "depth_frozen:nan:1"}) {
    try {
      parseFault(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

TEST(FaultSchedule, ActiveWindowsAndSingleEvents) {
  FaultSchedule s({parseFault("encoder_dropout:10:2"), parseFault("encoder_jump:5:0"), parseFault("encoder_jump:8:0")});
  EXPECT_FALSE(s.active(FaultType::kEncoderDropout, 9.99));
  EXPECT_TRUE(s.active(FaultType::kEncoderDropout, 10.0));
  EXPECT_TRUE(s.active(FaultType::kEncoderDropout, 11.99));
  EXPECT_FALSE(s.active(FaultType::kEncoderDropout, 12.0));
  EXPECT_FALSE(s.active(FaultType::kDepthDropout, 11.0));
  EXPECT_FALSE(s.fire(FaultType::kEncoderJump, 4.9));
  EXPECT_TRUE(s.fire(FaultType::kEncoderJump, 5.0));
  EXPECT_FALSE(s.fire(FaultType::kEncoderJump, 5.1));  // once
  EXPECT_TRUE(s.fire(FaultType::kEncoderJump, 9.0));   // the second one
  EXPECT_FALSE(s.fire(FaultType::kEncoderJump, 20.0));
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
