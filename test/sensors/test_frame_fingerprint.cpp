#include <gtest/gtest.h>

#include <random>

#include "wheelchair_nav/sensors/frame_fingerprint.hpp"

namespace wheelchair_nav {
namespace {

TEST(FrameFingerprint, EqualFramesMatchAndNoisyFramesDiffer) {
  std::mt19937 rng(3);
  std::vector<uint8_t> a(640 * 480 * 16);
  for (auto& b : a) b = static_cast<uint8_t>(rng());
  std::vector<uint8_t> b = a;
  EXPECT_EQ(frameFingerprint(a), frameFingerprint(b));
  // Depth noise touches most pixels: a frame with a tenth of its bytes changed is another frame.
  int differing = 0;
  for (int trial = 0; trial < 100; ++trial) {
    b = a;
    for (size_t i = 0; i < b.size(); i += 10) b[i] = static_cast<uint8_t>(b[i] + 1 + rng() % 200);
    differing += frameFingerprint(a) != frameFingerprint(b);
  }
  EXPECT_EQ(differing, 100);
  b = a;
  b.push_back(0);
  EXPECT_NE(frameFingerprint(a), frameFingerprint(b));  // the size counts
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
