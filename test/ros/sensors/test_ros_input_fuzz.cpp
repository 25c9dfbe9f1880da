// Randomised input (issue 6): arbitrary PointCloud2 headers and bytes go through the cloud
// check and, when it passes, through every reader the nodelets use (stridedFinitePoints, PCL's
// fromROSMsg); arbitrary WheelEncoders sequences go through the encoder odometry. Nothing may
// crash or read out of bounds (run under the sanitizer build to see the latter), and what comes
// out is finite. Seeded: a failure reproduces.
#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl_conversions/pcl_conversions.h>
#include <sensor_msgs/PointField.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "wheelchair_nav/localization/encoder/encoder_odometry.hpp"
#include "wheelchair_nav/localization/encoder/tick_counter.hpp"
#include "wheelchair_nav/ros/sensors/cloud_points.hpp"
#include "wheelchair_nav/ros/sensors/cloud_validation.hpp"

namespace wheelchair_nav {
namespace {

sensor_msgs::PointField field(const std::string& name, uint32_t offset, uint8_t datatype = sensor_msgs::PointField::FLOAT32) {
  sensor_msgs::PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = datatype;
  f.count = 1;
  return f;
}

/// A well-formed cloud with random layout: fields in any order and place, padding in points and rows.
sensor_msgs::PointCloud2 validCloud(std::mt19937& rng) {
  sensor_msgs::PointCloud2 msg;
  msg.width = std::uniform_int_distribution<uint32_t>(0, 40)(rng);
  msg.height = std::uniform_int_distribution<uint32_t>(1, 30)(rng);
  msg.point_step = std::uniform_int_distribution<uint32_t>(12, 32)(rng);
  std::vector<uint32_t> slots;
  for (uint32_t o = 0; o + 4 <= msg.point_step; o += 4) slots.push_back(o);
  std::shuffle(slots.begin(), slots.end(), rng);
  msg.fields = {field("x", slots[0]), field("y", slots[1]), field("z", slots[2])};
  msg.row_step = msg.width * msg.point_step + std::uniform_int_distribution<uint32_t>(0, 8)(rng);
  msg.data.resize(static_cast<size_t>(msg.row_step) * msg.height);
  std::uniform_real_distribution<float> coord(-5.0f, 5.0f);
  std::bernoulli_distribution nan(0.2);
  for (uint32_t v = 0; v < msg.height; ++v)
    for (uint32_t u = 0; u < msg.width; ++u)
      for (const auto& f : msg.fields) {
        const float value = nan(rng) ? std::numeric_limits<float>::quiet_NaN() : coord(rng);
        std::memcpy(&msg.data[v * msg.row_step + u * msg.point_step + f.offset], &value, sizeof value);
      }
  return msg;
}

/// Anything: a well-formed cloud, then none to four random corruptions of its header, fields,
/// steps or data (sizes, offsets, types, counts, truncation, random bytes).
sensor_msgs::PointCloud2 arbitraryCloud(std::mt19937& rng) {
  auto pick = [&](uint32_t lo, uint32_t hi) { return std::uniform_int_distribution<uint32_t>(lo, hi)(rng); };
  sensor_msgs::PointCloud2 msg = validCloud(rng);
  for (uint32_t i = 0, n = pick(0, 4); i < n; ++i) {
    switch (pick(0, 11)) {
      case 0: msg.width = pick(0, 200); break;
      case 1: msg.height = pick(0, 200); break;
      case 2: msg.point_step = pick(0, 40); break;
      case 3: msg.row_step = pick(0, 1) ? pick(0, 4000) : std::numeric_limits<uint32_t>::max() - pick(0, 3); break;
      case 4: msg.is_bigendian = true; break;
      case 5: if (!msg.fields.empty()) msg.fields.erase(msg.fields.begin() + pick(0, msg.fields.size() - 1)); break;
      case 6: if (!msg.fields.empty()) msg.fields[pick(0, msg.fields.size() - 1)].offset = pick(0, 64); break;
      case 7: if (!msg.fields.empty()) msg.fields[pick(0, msg.fields.size() - 1)].datatype = static_cast<uint8_t>(pick(0, 9)); break;
      case 8: if (!msg.fields.empty()) msg.fields[pick(0, msg.fields.size() - 1)].count = pick(0, 3); break;
      case 9: msg.data.resize(pick(0, static_cast<uint32_t>(msg.data.size()) + 64)); break;
      case 10: msg.fields.push_back(field(pick(0, 1) ? "x" : "intensity", pick(0, 40), static_cast<uint8_t>(pick(1, 8)))); break;
      default: for (auto& b : msg.data) b = static_cast<uint8_t>(pick(0, 255)); break;
    }
  }
  return msg;
}

size_t finitePoints(const sensor_msgs::PointCloud2& msg) {
  size_t n = 0;
  for (uint32_t v = 0; v < msg.height; ++v)
    for (uint32_t u = 0; u < msg.width; ++u) {
      bool finite = true;
      for (const auto& f : msg.fields) {
        float value;
        std::memcpy(&value, &msg.data[v * msg.row_step + u * msg.point_step + f.offset], sizeof value);
        finite = finite && std::isfinite(value);
      }
      n += finite;
    }
  return n;
}

TEST(CloudInput, WellFormedCloudsPassAndEveryFinitePointIsRead) {
  std::mt19937 rng(11);
  for (int i = 0; i < 500; ++i) {
    sensor_msgs::PointCloud2 msg = validCloud(rng);
    ASSERT_EQ(cloudProblem(msg), "") << "case " << i;
    msg.height = 1;  // unorganised: every point is read
    msg.data.resize(msg.row_step);
    const std::vector<Eigen::Vector3f> points = stridedFinitePoints(msg, 3, Eigen::Isometry3f::Identity());
    EXPECT_EQ(points.size(), finitePoints(msg)) << "case " << i;
  }
}

TEST(CloudInput, ArbitraryCloudsAreRefusedOrReadSafely) {
  std::mt19937 rng(12);
  size_t accepted = 0, refused = 0;
  for (int i = 0; i < 20000; ++i) {
    const sensor_msgs::PointCloud2 msg = arbitraryCloud(rng);
    const std::string problem = cloudProblem(msg);
    if (!problem.empty()) {
      ++refused;
      continue;
    }
    ++accepted;
    const int stride = static_cast<int>(i % 5) - 1;  // -1 .. 3: the reader must cope with any
    for (const Eigen::Vector3f& p : stridedFinitePoints(msg, stride, Eigen::Isometry3f::Identity()))
      ASSERT_TRUE(p.allFinite());
    pcl::PointCloud<pcl::PointXYZ> cloud;
    cloudFromMsg(msg, cloud);
    EXPECT_EQ(cloud.size(), static_cast<size_t>(msg.width) * msg.height) << "case " << i;
  }
  // Both branches were exercised.
  EXPECT_GT(accepted, 2000u);
  EXPECT_GT(refused, 2000u);
}

TEST(CloudInput, TheCheckNamesWhatIsWrong) {
  std::mt19937 rng(13);
  sensor_msgs::PointCloud2 msg = validCloud(rng);
  msg.width = std::max<uint32_t>(msg.width, 1);
  msg.row_step = msg.width * msg.point_step;
  msg.data.resize(static_cast<size_t>(msg.row_step) * msg.height);
  ASSERT_EQ(cloudProblem(msg), "");
  sensor_msgs::PointCloud2 bad = msg;
  bad.data.pop_back();
  EXPECT_NE(cloudProblem(bad).find("shorter"), std::string::npos);
  bad = msg;
  bad.fields.pop_back();
  EXPECT_NE(cloudProblem(bad).find("'z'"), std::string::npos);
  bad = msg;
  bad.fields[0].datatype = sensor_msgs::PointField::FLOAT64;
  EXPECT_NE(cloudProblem(bad).find("float32"), std::string::npos);
  bad = msg;
  bad.fields[1].offset = bad.point_step;
  EXPECT_NE(cloudProblem(bad).find("past point_step"), std::string::npos);
  bad = msg;
  bad.row_step = bad.width * bad.point_step - 1;
  EXPECT_NE(cloudProblem(bad).find("row_step"), std::string::npos);
}

TEST(EncoderInput, ArbitraryReadingsKeepTheOdometryFinite) {
  std::mt19937 rng(21);
  for (int run = 0; run < 50; ++run) {
    EncoderOdometryConfig config;
    config.counter_bits = std::uniform_int_distribution<int>(8, 32)(rng);
    EncoderOdometry odometry(config);
    double t = 1.0;
    int64_t left = std::uniform_int_distribution<int64_t>(-(int64_t{1} << 31), (int64_t{1} << 31) - 1)(rng);
    int64_t right = left;
    for (int i = 0; i < 2000; ++i) {
      const int kind = std::uniform_int_distribution<int>(0, 99)(rng);
      if (kind < 3) t -= std::uniform_real_distribution<double>(0.0, 50.0)(rng);      // a loop, a bad clock
      else if (kind < 5) { /* a repeated stamp */ }
      else t += std::uniform_real_distribution<double>(1e-4, 0.05)(rng);
      if (kind >= 5 && kind < 8) {  // an absurd jump on one wheel
        left += std::uniform_int_distribution<int64_t>(-(int64_t{1} << 30), int64_t{1} << 30)(rng);
      } else {
        left += std::uniform_int_distribution<int64_t>(-40, 40)(rng);
        right += std::uniform_int_distribution<int64_t>(-40, 40)(rng);
      }
      // The wire carries int32 counters of the hardware's width.
      const auto wire = [&](int64_t ticks) { return static_cast<int32_t>(wrapTicks(ticks, config.counter_bits)); };
      const uint32_t tpr = std::uniform_int_distribution<uint32_t>(1, 1u << 16)(rng);
      odometry.update(t, wire(left), wire(right), tpr);
      const Pose2D& p = odometry.pose();
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw)) << "run " << run << " step " << i;
      ASSERT_TRUE(odometry.covariance().allFinite()) << "run " << run << " step " << i;
      ASSERT_TRUE(std::isfinite(odometry.linearVelocity()) && std::isfinite(odometry.angularVelocity()));
    }
  }
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
