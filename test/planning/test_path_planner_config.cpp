// The path planner's parameters (readPathPlannerNodeConfig through YamlParamReader, as the nodelet
// reads its ROS parameters): tf_timeout, a wait for the chair's pose that blocks the planner's
// queue, is bounded to [0, 1] s (issue 22, finding 10), a fatal error naming it otherwise.
#include <gtest/gtest.h>

#include <fstream>

#include "validation_expectations.hpp"
#include "wheelchair_nav/common/yaml_param_reader.hpp"
#include "wheelchair_nav/planning/path_planner_config_reader.hpp"

namespace wheelchair_nav {
namespace {

PathPlannerNodeConfig readYaml(const std::string& yaml) {
  const std::string path = testing::TempDir() + "/path_planner_params.yaml";
  std::ofstream(path) << yaml;
  return readPathPlannerNodeConfig(YamlParamReader({path}));
}

TEST(PathPlannerConfig, TfTimeoutIsBounded) {
  for (const char* yaml : {"tf_timeout: 5.0\n", "tf_timeout: 1.01\n", "tf_timeout: -0.1\n"})
    test::expectReadRefusesNaming([](const std::string& y) { readYaml(y); }, yaml, "tf_timeout");
  EXPECT_EQ(readYaml("tf_timeout: 1.0\n").tf_timeout, 1.0);
  EXPECT_EQ(readYaml("tf_timeout: 0.2\n").tf_timeout, 0.2);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
