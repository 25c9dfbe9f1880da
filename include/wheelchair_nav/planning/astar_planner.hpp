#pragma once
// A* on the inflated 2-D grid (paper V-C, Hart, Nilsson & Raphael [29]): 8-connected, octile
// heuristic, which is exact on an empty grid, so A* expands little more than the path there.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "wheelchair_nav/planning/cell_traversability.hpp"
#include "wheelchair_nav/mapping/grid2d.hpp"
#include "wheelchair_nav/planning/plan_status.hpp"

namespace wheelchair_nav {

struct AStarConfig {
  CellTraversability traversability;  ///< which cells are free (unknown ones included or not)
  /// Step cost multiplier >= 1 for entering an unknown cell when unknown_is_free: > 1 prefers
  /// seen free space without forbidding the unseen (the octile heuristic stays admissible).
  double unknown_cost_factor = 1.0;
  /// false: a diagonal step needs both cells it squeezes between to be free, so that the
  /// straight segment between the two cell centres never clips a blocked cell's corner.
  bool allow_diagonal_corner_cutting = false;
  /// Empty when valid, else "name: why".
  std::string validate() const;
};

struct AStarResult {
  PlanStatus status = PlanStatus::kNoPath;
  /// World coordinates: the exact start, the centres of the cells in between, the exact goal
  /// (two points when both lie in one cell). Empty unless kSuccess.
  std::vector<Eigen::Vector2d> path;
  double cost = 0.0;        ///< in cell steps (1 straight, sqrt 2 diagonal, times the unknown factor)
  size_t expanded_nodes = 0;  ///< cells taken off the open list
};

class AStarPlanner {
 public:
  /// Throws std::invalid_argument naming the bad parameter.
  explicit AStarPlanner(AStarConfig config);

  /// Plans from start to goal (world coordinates) on `grid`, usually the inflated one.
  /// Keeps scratch buffers between calls: not for concurrent calls on one instance.
  AStarResult plan(const Grid2D& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal);

  const AStarConfig& config() const { return config_; }

 private:
  AStarConfig config_;
  struct OpenEntry {
    float f;  ///< g + h
    float h;  ///< ties on f go to the entry nearer the goal
    int32_t cell;
  };

  // Flat per-cell state, sized to the grid. A cell's g and parent are valid when its
  // seen_ stamp is the current search's id, it is closed when its closed_ stamp is: nothing
  // is cleared between calls.
  std::vector<float> g_;
  std::vector<int32_t> parent_;
  std::vector<uint32_t> seen_;
  std::vector<uint32_t> closed_;
  uint32_t search_id_ = 0;
  std::vector<OpenEntry> heap_;  ///< binary min-heap on (f, h); stale entries are skipped
};

}  // namespace wheelchair_nav
