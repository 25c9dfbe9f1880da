#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "wheelchair_nav/common/yaml_param_reader.hpp"
#include "wheelchair_nav/localization/icp/icp_config_reader.hpp"
#include "wheelchair_nav/localization/icp_parameter_search.hpp"
#include "wheelchair_nav/localization/offline_steps_csv.hpp"

namespace wheelchair_nav {
namespace {

std::string temporaryPath(const std::string& name) {
  return "/tmp/test_icp_parameter_search_" + std::to_string(getpid()) + "_" + name;
}

TEST(IcpParameterSearch, EveryDimensionSetsWhatItReads) {
  for (const IcpSearchDimension& d : icpSearchDimensions()) {
    ASSERT_FALSE(d.values.empty()) << d.name;
    for (double v : d.values) {
      IcpConfig config;
      d.set(config, v);
      EXPECT_DOUBLE_EQ(d.get(config), v) << d.name;
    }
  }
}

TEST(IcpParameterSearch, TheWrittenYamlLoadsAsTheSameConfig) {
  IcpConfig config;
  config.preprocess.stride = 3;
  config.max_correspondence_distance_m = 0.05;
  config.max_iterations = 8;
  config.convergence_translation_m = config.convergence_rotation_rad = 1e-5;
  config.target = IcpTarget::kKeyframe;
  config.keyframe_distance_m = 0.3;
  config.keyframe_angle_deg = 15.0;
  const std::string path = temporaryPath("icp.yaml");
  writeIcpCalibrationYaml(path, config, "a test");
  const IcpConfig loaded = readIcpConfig(YamlParamReader(path));
  std::remove(path.c_str());
  EXPECT_EQ(loaded.preprocess.stride, 3);
  EXPECT_DOUBLE_EQ(loaded.max_correspondence_distance_m, 0.05);
  EXPECT_EQ(loaded.max_iterations, 8);
  EXPECT_DOUBLE_EQ(loaded.convergence_translation_m, 1e-5);
  EXPECT_DOUBLE_EQ(loaded.convergence_rotation_rad, 1e-5);
  EXPECT_EQ(loaded.target, IcpTarget::kKeyframe);
  EXPECT_DOUBLE_EQ(loaded.keyframe_distance_m, 0.3);
  EXPECT_DOUBLE_EQ(loaded.keyframe_angle_deg, 15.0);
  EXPECT_EQ(loaded.method, config.method);
  EXPECT_EQ(loaded.preprocess.downsample, config.preprocess.downsample);
  EXPECT_THROW(writeIcpCalibrationYaml("/nonexistent/dir/icp.yaml", config, "x"), std::runtime_error);
}

TEST(OfflineStepsCsv, OneRowPerStepTruthEmptyWhereMissing) {
  OfflineOdometryResult result;
  OfflineStepTrace with_truth;
  with_truth.t0 = 1.0;
  with_truth.t1 = 1.5;
  with_truth.registered = with_truth.icp_used = true;
  with_truth.encoder[kIncX] = 0.25;
  with_truth.truth = Vector6d::Zero();
  (*with_truth.truth)[kIncYaw] = 0.125;
  OfflineStepTrace without_truth;
  without_truth.t0 = 1.5;
  without_truth.t1 = 2.0;
  result.steps = {with_truth, without_truth};
  const std::string path = temporaryPath("steps.csv");
  writeOfflineStepsCsv(path, result);
  std::ifstream in(path);
  std::string header, first, second, extra;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_FALSE(std::getline(in, extra));
  std::remove(path.c_str());
  EXPECT_EQ(header.rfind("t0,t1,registered,icp_used,learned,", 0), 0u);
  EXPECT_EQ(first, "1,1.5,1,1,0,0,0,0,0.25,0,0,0,0,0,0,0.125,1,0,1,inf,inf");
  EXPECT_EQ(second, "1.5,2,0,0,0,0,0,0,0,0,0,0,0,0,,,1,0,1,inf,inf");
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
