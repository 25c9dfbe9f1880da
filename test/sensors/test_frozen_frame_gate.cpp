// FrozenFrameGate: a frame identical to the previous one is refused (a camera repeating its
// last frame), for as long as the camera repeats it; a changed frame passes; frames with no
// return at all are never called frozen; a decoded image is compared by its pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "wheelchair_nav/sensors/depth_decoding.hpp"
#include "wheelchair_nav/sensors/frozen_frame_gate.hpp"

namespace wheelchair_nav {
namespace {

/// A noisy 64 x 48 depth image in millimetres, as a camera would send it.
DepthImage noisyImage(std::mt19937& rng) {
  std::normal_distribution<double> noise(2000.0, 5.0);
  DepthImage depth;
  depth.width = 64;
  depth.height = 48;
  for (int i = 0; i < 64 * 48; ++i) depth.values.push_back(static_cast<uint16_t>(std::lround(noise(rng))));
  return depth;
}

CameraIntrinsics intrinsicsOf(const DepthImage& depth) {
  CameraIntrinsics k;
  k.width = depth.width;
  k.height = depth.height;
  k.fx = k.fy = 50.0;
  k.cx = 31.5;
  k.cy = 23.5;
  return k;
}

TEST(FrozenFrameGate, RefusesRepeatsForAsLongAsTheyLast) {
  std::mt19937 rng(7);
  FrozenFrameGate gate;
  const DepthImage a = noisyImage(rng), b = noisyImage(rng);
  const auto cloud_a = depthImageToCloud(a, intrinsicsOf(a)), cloud_b = depthImageToCloud(b, intrinsicsOf(b));
  EXPECT_FALSE(gate.repeatsPrevious(a, *cloud_a));  // the first frame has nothing to repeat
  EXPECT_TRUE(gate.repeatsPrevious(a, *cloud_a));
  EXPECT_TRUE(gate.repeatsPrevious(a, *cloud_a));  // still frozen
  EXPECT_FALSE(gate.repeatsPrevious(b, *cloud_b));  // the camera is back
  EXPECT_FALSE(gate.repeatsPrevious(a, *cloud_a));  // a frame seen before, but not just before
  // The bytes as sent: the same for a message's data.
  const std::vector<uint8_t> bytes(reinterpret_cast<const uint8_t*>(b.values.data()),
                                   reinterpret_cast<const uint8_t*>(b.values.data() + b.values.size()));
  FrozenFrameGate raw;
  EXPECT_FALSE(raw.repeatsPrevious(bytes.data(), bytes.size(), *cloud_b));
  EXPECT_TRUE(raw.repeatsPrevious(bytes.data(), bytes.size(), *cloud_b));
}

TEST(FrozenFrameGate, FramesWithoutAReturnAreNotFrozen) {
  DepthImage blind;
  blind.width = 64;
  blind.height = 48;
  blind.values.assign(64 * 48, 0);  // no return anywhere: alike, but they fail as empty later
  const auto cloud = depthImageToCloud(blind, intrinsicsOf(blind));
  FrozenFrameGate gate;
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(gate.repeatsPrevious(blind, *cloud)) << "frame " << i;
}

TEST(FrozenFrameGate, FloatImagesAreComparedByTheirMetres) {
  std::mt19937 rng(8);
  DepthImage a = noisyImage(rng);
  a.metres.clear();
  for (uint16_t mm : a.values) a.metres.push_back(0.001f * mm);
  a.values.clear();
  const auto cloud_a = depthImageToCloud(a, intrinsicsOf(a));
  FrozenFrameGate gate;
  EXPECT_FALSE(gate.repeatsPrevious(a, *cloud_a));
  EXPECT_TRUE(gate.repeatsPrevious(a, *cloud_a));
  // A tenth of a millimetre on every 7th pixel (noise touches most): another frame in metres.
  DepthImage b = a;
  for (size_t i = 0; i < b.metres.size(); i += 7) b.metres[i] += 0.0001f;
  EXPECT_FALSE(gate.repeatsPrevious(b, *depthImageToCloud(b, intrinsicsOf(b))));
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
