// The Kinect v1 depth conversions: the 11-bit disparity model both ways, whole frames into
// 16UC1 millimetres and 32FC1 metres, the parameter names, the factory intrinsics.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "validation_expectations.hpp"
#include "wheelchair_nav/sensors/kinect_depth.hpp"

using namespace wheelchair_nav;

TEST(KinectDisparityModel, KnownRawValuesGiveTheKinectsRange) {
  const KinectDisparityModel model;
  // 1 / (3.3309495161 - 0.0030711016 raw): raw 0 is 0.30 m, raw 1000 is 3.85 m.
  EXPECT_NEAR(model.metres(0), 1.0 / 3.3309495161, 1e-9);
  EXPECT_NEAR(model.metres(1000), 1.0 / (3.3309495161 - 3.0711016), 1e-9);
  EXPECT_NEAR(model.metres(1000), 3.848, 0.01);
  EXPECT_EQ(model.metres(kKinectRawNoValue), 0.0);
  EXPECT_EQ(model.metres(2046), 0.0);  // past the model's infinity (raw ~1084.6)
}

TEST(KinectDisparityModel, RawOfMetresInvertsToWithinHalfAStep) {
  const KinectDisparityModel model;
  for (double z = 0.5; z <= 8.0; z += 0.05) {
    const uint16_t raw = model.raw(z);
    ASSERT_LT(raw, kKinectRawNoValue) << z;
    // Half a raw step in inverse depth.
    EXPECT_NEAR(1.0 / model.metres(raw), 1.0 / z, 0.5 * -model.inverse_depth_scale + 1e-12) << z;
  }
  EXPECT_EQ(model.raw(0.0), kKinectRawNoValue);
  EXPECT_EQ(model.raw(-1.0), kKinectRawNoValue);
  EXPECT_EQ(model.raw(std::nan("")), kKinectRawNoValue);
  EXPECT_EQ(model.raw(0.1), kKinectRawNoValue);  // nearer than raw 0
}

TEST(KinectDisparityModel, ValidateNamesTheBadCoefficient) {
  EXPECT_EQ(KinectDisparityModel{}.validate(), "");
  const auto negative_offset = [](KinectDisparityModel& m) { m.inverse_depth_offset = -1.0; };
  test::expectProblemsName(KinectDisparityModel{}, test::KeyAt::kStart, {
      {"inverse_depth_scale:", [](auto& m) { m.inverse_depth_scale = 0.001; }},
      {"inverse_depth_offset:", negative_offset},
  });
  EXPECT_THROW(KinectDepthConverter{test::edited(KinectDisparityModel{}, negative_offset)}, std::invalid_argument);
}

TEST(KinectDepthConverter, RawFrameIntoMillimetresAndMetres) {
  const KinectDepthConverter converter;
  const KinectDisparityModel& model = converter.model();
  const std::vector<uint16_t> raw = {model.raw(1.0), model.raw(2.5), kKinectRawNoValue, 5000, model.raw(4.0)};
  std::vector<uint16_t> mm;
  converter.toMillimetres(KinectDepthFormat::kRaw11Bit, raw.data(), raw.size(), mm);
  ASSERT_EQ(mm.size(), raw.size());
  EXPECT_NEAR(mm[0], 1000, 2);   // step at 1 m: 3 mm
  EXPECT_NEAR(mm[1], 2500, 10);  // step at 2.5 m: 19 mm
  EXPECT_EQ(mm[2], 0);
  EXPECT_EQ(mm[3], 0);  // not an 11-bit value
  EXPECT_NEAR(mm[4], 4000, 25);
  EXPECT_EQ(mm[0], static_cast<uint16_t>(std::lround(1000.0 * model.metres(raw[0]))));

  std::vector<float> m;
  converter.toMetres(KinectDepthFormat::kRaw11Bit, raw.data(), raw.size(), m);
  ASSERT_EQ(m.size(), raw.size());
  EXPECT_FLOAT_EQ(m[0], 0.001f * mm[0]);
  EXPECT_TRUE(std::isnan(m[2]));  // REP-118: NaN where there is no return
  EXPECT_TRUE(std::isnan(m[3]));
}

TEST(KinectDepthConverter, DeviceMillimetresPassThrough) {
  const KinectDepthConverter converter;
  const std::vector<uint16_t> in = {0, 523, 4096, 9999};
  std::vector<uint16_t> mm;
  converter.toMillimetres(KinectDepthFormat::kMillimetres, in.data(), in.size(), mm);
  EXPECT_EQ(mm, in);
  std::vector<float> m;
  converter.toMetres(KinectDepthFormat::kMillimetres, in.data(), in.size(), m);
  EXPECT_TRUE(std::isnan(m[0]));
  EXPECT_FLOAT_EQ(m[1], 0.523f);
  EXPECT_FLOAT_EQ(m[3], 9.999f);
}

TEST(KinectDepthNames, ParseAndRefuse) {
  EXPECT_EQ(parseKinectDepthFormat("11bit"), KinectDepthFormat::kRaw11Bit);
  EXPECT_EQ(parseKinectDepthFormat("mm"), KinectDepthFormat::kMillimetres);
  EXPECT_THROW(parseKinectDepthFormat("registered"), std::invalid_argument);
  EXPECT_EQ(parseDepthImageEncoding("16UC1"), DepthImageEncoding::kMillimetres16UC1);
  EXPECT_EQ(parseDepthImageEncoding("32FC1"), DepthImageEncoding::kMetres32FC1);
  EXPECT_THROW(parseDepthImageEncoding("mono16"), std::invalid_argument);
}

TEST(KinectV1DepthIntrinsics, VgaAtTheIrCamerasFocalLength) {
  const CameraIntrinsics k = kinectV1DepthIntrinsics();
  EXPECT_EQ(k.width, 640);
  EXPECT_EQ(k.height, 480);
  EXPECT_NEAR(k.fx, 575.8, 0.1);
  EXPECT_EQ(k.fx, k.fy);
  EXPECT_EQ(k.cx, 319.5);
  EXPECT_EQ(k.cy, 239.5);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
