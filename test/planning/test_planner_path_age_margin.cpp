// The planner's paths must be young enough for the controller, whose config it does not read:
// checked here over the two shipped YAMLs. The planner stamps a path with the chair's pose it
// starts from (planAndDrive -> PlannerIo::sendPlan, start->stamp), and plans from a pose up
// to its pose_timeout old (PlannerIo::chairPosition, checked before planning); the controller
// refuses a path older than max_path_age on arrival. So the planner's pose_timeout, plus what
// a plan takes after that check (planning, the waypoints' transport), must stay within it.
#include <gtest/gtest.h>

#include <string>

#include "wheelchair_nav/common/yaml_param_reader.hpp"
#include "wheelchair_nav/control/base_controller_config_reader.hpp"
#include "wheelchair_nav/planning/path_planner_config_reader.hpp"

namespace wheelchair_nav {
namespace {

std::string configPath(const std::string& name) { return std::string(WHEELCHAIR_NAV_SOURCE_DIR) + "/config/" + name; }

// A* + smoothing take 1.8 ms at p95 on the bench's 10 x 10 m grid (docs/results.md; target
// 50 ms): 0.5 s leaves room for a grid grown towards max_grid_cells on a busy core.
constexpr double kPlanningAllowance = 0.5;  // s

TEST(PlannerPathAgeMargin, ThePlannersPathsAreYoungEnoughForTheController) {
  const PathPlannerNodeConfig planner = readPathPlannerNodeConfig(YamlParamReader(configPath("path_planner.yaml")));
  const BaseControllerNodeConfig controller =
      readBaseControllerConfig(YamlParamReader(configPath("base_controller.yaml")), WHEELCHAIR_NAV_SOURCE_DIR);
  EXPECT_LE(planner.goal.pose_timeout + kPlanningAllowance, controller.path_age.max_path_age)
      << "a plan from a pose the planner still takes (pose_timeout " << planner.goal.pose_timeout << " s) arrives "
      << "older than the controller's max_path_age (" << controller.path_age.max_path_age << " s) and is refused";
  // The struct defaults (the nodelets' without a YAML) keep the same margin.
  EXPECT_LE(NavigationGoalConfig{}.pose_timeout + kPlanningAllowance, PathAgeConfig{}.max_path_age);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
