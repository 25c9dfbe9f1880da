// Depth decoding, the one every input uses: 16-bit rows with their units (REP-118's
// millimetres, TUM's 5000 per metre) and 32FC1 rows in metres kept as they are, what counts as
// no return in each (REP-118), rows with padding, bytes that do not hold an image, and the
// points of either encoding.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

#include "wheelchair_nav/sensors/depth_decoding.hpp"

namespace wheelchair_nav {
namespace {

/// `rows` of pixels, each row followed by `padding` bytes (a step wider than the pixels).
template <typename Pixel>
std::vector<uint8_t> bytesOf(const std::vector<std::vector<Pixel>>& rows, size_t padding) {
  std::vector<uint8_t> bytes;
  for (const auto& row : rows) {
    const size_t at = bytes.size();
    bytes.resize(at + row.size() * sizeof(Pixel) + padding, 0xAB);
    std::memcpy(bytes.data() + at, row.data(), row.size() * sizeof(Pixel));
  }
  return bytes;
}

TEST(DepthDecoding, SixteenBitRowsKeepTheirValuesAndUnits) {
  const std::vector<uint8_t> bytes = bytesOf<uint16_t>({{1000, 0, 2500}, {65535, 1, 0}}, 2);
  DepthImage depth;
  ASSERT_EQ(decodeDepthImage(bytes.data(), bytes.size(), 8, 3, 2, DepthPixelType::kUnsigned16, depth), "");
  EXPECT_EQ(depth.width, 3);
  EXPECT_EQ(depth.height, 2);
  EXPECT_EQ(depth.units_per_metre, 1000.0);  // REP-118's millimetres by default
  EXPECT_EQ(depth.values, (std::vector<uint16_t>{1000, 0, 2500, 65535, 1, 0}));  // the padding skipped
  EXPECT_TRUE(depth.metres.empty());
  const DepthMetres metres(depth);
  ASSERT_EQ(metres.size(), 6u);
  EXPECT_FLOAT_EQ(metres[0], 1.0f);
  EXPECT_TRUE(std::isnan(metres[1]));  // 0: no return
  EXPECT_FLOAT_EQ(metres[2], 2.5f);
  EXPECT_FLOAT_EQ(metres[3], 65.535f);
  EXPECT_FLOAT_EQ(metres[4], 0.001f);
}

TEST(DepthDecoding, TumUnitsAreFiveThousandPerMetre) {
  const std::vector<uint8_t> bytes = bytesOf<uint16_t>({{5000, 12345, 0}}, 0);
  DepthImage depth;
  ASSERT_EQ(decodeDepthImage(bytes.data(), bytes.size(), 6, 3, 1, DepthPixelType::kUnsigned16, depth, 5000.0), "");
  EXPECT_EQ(depth.units_per_metre, 5000.0);
  const DepthMetres metres(depth);
  EXPECT_FLOAT_EQ(metres[0], 1.0f);
  EXPECT_FLOAT_EQ(metres[1], 2.469f);
  EXPECT_TRUE(std::isnan(metres[2]));
}

TEST(DepthDecoding, FloatRowsStayInMetresNotRoundedToMillimetres) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const std::vector<uint8_t> bytes = bytesOf<float>({{1.2344f, nan, inf, -inf}, {0.0f, -1.0f, 4.0001f, 0.0004f}}, 4);
  DepthImage depth;
  ASSERT_EQ(decodeDepthImage(bytes.data(), bytes.size(), 20, 4, 2, DepthPixelType::kFloat32Metres, depth), "");
  EXPECT_TRUE(depth.values.empty());
  ASSERT_EQ(depth.metres.size(), 8u);
  EXPECT_EQ(depth.metres[0], 1.2344f);  // as sent, NaN and all
  EXPECT_TRUE(std::isnan(depth.metres[1]));
  EXPECT_EQ(depth.metres[2], inf);
  const DepthMetres metres(depth);
  EXPECT_EQ(metres[0], 1.2344f);  // not 1.234
  EXPECT_EQ(metres[6], 4.0001f);
  EXPECT_EQ(metres[7], 0.0004f);  // below a millimetre: a return all the same
  // REP-118: NaN no return, +Inf too far, -Inf too near; 0 and negative depths are no return too.
  for (size_t i : {1, 2, 3, 4, 5}) EXPECT_TRUE(std::isnan(metres[i])) << "pixel " << i;
}

TEST(DepthDecoding, RefusesBytesThatDoNotHoldTheImageAndLeavesItAlone) {
  const std::vector<uint8_t> bytes = bytesOf<uint16_t>({{1, 2}, {3, 4}}, 0);
  DepthImage depth;
  depth.width = 7;
  const auto decode = [&](size_t size, size_t step, int w, int h, DepthPixelType type, double units = 1000.0) {
    return decodeDepthImage(bytes.data(), size, step, w, h, type, depth, units);
  };
  EXPECT_NE(decode(bytes.size(), 3, 2, 2, DepthPixelType::kUnsigned16).find("step"), std::string::npos);
  EXPECT_NE(decode(bytes.size(), 4, 2, 2, DepthPixelType::kFloat32Metres).find("step"), std::string::npos);  // 4-byte pixels
  EXPECT_NE(decode(bytes.size() - 1, 4, 2, 2, DepthPixelType::kUnsigned16).find("shorter"), std::string::npos);
  EXPECT_NE(decode(bytes.size(), 4, 2, 3, DepthPixelType::kUnsigned16).find("shorter"), std::string::npos);
  EXPECT_NE(decode(bytes.size(), 4, -2, 2, DepthPixelType::kUnsigned16).find("negative"), std::string::npos);
  EXPECT_NE(decode(bytes.size(), 4, 2, 2, DepthPixelType::kUnsigned16, 0.0).find("units_per_metre"), std::string::npos);
  EXPECT_EQ(depth.width, 7);  // left alone
  EXPECT_TRUE(depth.values.empty());
  EXPECT_EQ(decodeDepthImage(nullptr, 0, 0, 0, 0, DepthPixelType::kUnsigned16, depth), "");  // an empty image is one
  EXPECT_EQ(depth.width, 0);
}

TEST(DepthDecoding, RefusesAnInconsistentImage) {
  DepthImage depth;
  depth.width = 2;
  depth.height = 2;
  depth.values = {1, 2, 3};
  EXPECT_THROW(DepthMetres{depth}, std::invalid_argument);  // a pixel short
  depth.values.push_back(4);
  depth.metres = {1.0f, 1.0f, 1.0f, 1.0f};
  EXPECT_THROW(DepthMetres{depth}, std::invalid_argument);  // two encodings at once
  depth.metres.clear();
  depth.units_per_metre = 0.0;
  EXPECT_THROW(DepthMetres{depth}, std::invalid_argument);
  depth.units_per_metre = 1000.0;
  EXPECT_NO_THROW(DepthMetres{depth});
  depth.values.clear();
  depth.metres = {1.0f, 1.0f, 1.0f, 1.0f};
  EXPECT_NO_THROW(DepthMetres{depth});
}

TEST(DepthDecoding, BothEncodingsMakeThePinholePoints) {
  CameraIntrinsics k;
  k.width = 3;
  k.height = 2;
  k.fx = 2.0;
  k.fy = 4.0;
  k.cx = 1.0;
  k.cy = 0.5;
  DepthImage millimetres;
  millimetres.width = 3;
  millimetres.height = 2;
  millimetres.values = {0, 2000, 1500, 3000, 0, 1000};
  DepthImage metres = millimetres;
  metres.values.clear();
  metres.metres = {std::nanf(""), 2.0f, 1.5f, 3.0f, 0.0f, 1.0f};
  for (const DepthImage* depth : {&millimetres, &metres}) {
    const auto cloud = depthImageToCloud(*depth, k);
    ASSERT_EQ(cloud->width, 3u);
    ASSERT_EQ(cloud->height, 2u);
    EXPECT_FALSE(cloud->is_dense);
    EXPECT_TRUE(std::isnan(cloud->at(0, 0).z));
    EXPECT_TRUE(std::isnan(cloud->at(0, 0).x));
    EXPECT_TRUE(std::isnan(cloud->at(1, 1).z));
    const pcl::PointXYZ& p = cloud->at(2, 0);  // (u, v) = (2, 0), z = 1.5
    EXPECT_FLOAT_EQ(p.z, 1.5f);
    EXPECT_FLOAT_EQ(p.x, 0.75f);     // 1.5 (2 - 1) / 2
    EXPECT_FLOAT_EQ(p.y, -0.1875f);  // 1.5 (0 - 0.5) / 4
    const pcl::PointXYZ& q = cloud->at(0, 1);  // (0, 1), z = 3
    EXPECT_FLOAT_EQ(q.x, -1.5f);
    EXPECT_FLOAT_EQ(q.y, 0.375f);
  }
  CameraIntrinsics wrong = k;
  wrong.width = 4;
  EXPECT_THROW(depthImageToCloud(millimetres, wrong), std::invalid_argument);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
