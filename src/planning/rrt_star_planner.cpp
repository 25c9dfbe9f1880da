#include "wheelchair_nav/planning/rrt_star_planner.hpp"

#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "wheelchair_nav/common/validated.hpp"
#include "wheelchair_nav/planning/grid_state_validity_checker.hpp"

namespace wheelchair_nav {

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::string RrtStarConfig::validate() const {
  const std::string rule = traversability.validate();
  if (!rule.empty()) return "traversability." + rule;
  std::ostringstream why;
  if (!(time_limit > 0.0 && time_limit <= 3600.0)) why << "time_limit: must be in (0, 3600] s, got " << time_limit;
  else if (!(range >= 0.0 && std::isfinite(range))) why << "range: must be >= 0, got " << range;
  else if (!(goal_bias >= 0.0 && goal_bias <= 1.0)) why << "goal_bias: must be in [0, 1], got " << goal_bias;
  else if (!(motion_resolution_cells > 0.0 && motion_resolution_cells <= 10.0))
    why << "motion_resolution_cells: must be in (0, 10], got " << motion_resolution_cells;
  return why.str();
}

RrtStarPlanner::RrtStarPlanner(RrtStarConfig config) : config_(validated(config, "RrtStarConfig")) {}

RrtStarResult RrtStarPlanner::plan(const Grid2D& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) const {
  RrtStarResult result;
  const CellTraversability& rule = config_.traversability;
  if (const PlanStatus endpoints = endpointStatus(grid, rule, start, goal); endpoints != PlanStatus::kSuccess) {
    result.status = endpoints;
    return result;
  }

  const ob::SpaceInformationPtr si = makeGridSpaceInformation(grid, rule, config_.motion_check, config_.motion_resolution_cells);
  og::SimpleSetup setup(si);
  ob::ScopedState<ob::RealVectorStateSpace> start_state(si->getStateSpace()), goal_state(si->getStateSpace());
  start_state[0] = start.x();
  start_state[1] = start.y();
  goal_state[0] = goal.x();
  goal_state[1] = goal.y();
  setup.setStartAndGoalStates(start_state, goal_state, 1e-6 * grid.resolution);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  setup.setOptimizationObjective(objective);  // no cost threshold: refine until the time limit
  auto planner = std::make_shared<og::RRTstar>(si);
  if (config_.range > 0.0) planner->setRange(config_.range);
  planner->setGoalBias(config_.goal_bias);
  setup.setPlanner(planner);

  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  setup.getProblemDefinition()->setIntermediateSolutionCallback(
      [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost) {
        if (result.first_solution_time < 0.0)
          result.first_solution_time = std::chrono::duration<double>(Clock::now() - t0).count();
      });
  const ob::PlannerStatus status = setup.solve(config_.time_limit);
  result.solve_time = std::chrono::duration<double>(Clock::now() - t0).count();
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !setup.haveExactSolutionPath()) {
    result.status = PlanStatus::kNoPath;
    return result;
  }
  result.status = PlanStatus::kSuccess;
  for (const ob::State* state : setup.getSolutionPath().getStates()) {
    const auto* xy = state->as<ob::RealVectorStateSpace::StateType>();
    result.path.emplace_back(xy->values[0], xy->values[1]);
  }
  return result;
}

}  // namespace wheelchair_nav
