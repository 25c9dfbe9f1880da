#include "wheelchair_nav/planning/astar_planner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "wheelchair_nav/common/validated.hpp"

namespace wheelchair_nav {

namespace {

constexpr float kSqrt2 = 1.41421356237f;
// Weight of h in f: among the many equal-cost paths of open space, prefer the cells nearer
// the goal instead of flooding the whole parallelogram between start and goal (float
// rounding defeats exact ties). Costs stay within 1e-5 of optimal (relative).
constexpr float kTieBreak = 1.0f + 1e-5f;

/// Octile distance: the exact cost between two cells on an obstacle-free 8-connected grid.
float octile(int dx, int dy) {
  const int ax = std::abs(dx), ay = std::abs(dy);
  return static_cast<float>(std::max(ax, ay) - std::min(ax, ay)) + kSqrt2 * static_cast<float>(std::min(ax, ay));
}

}  // namespace

std::string AStarConfig::validate() const {
  const std::string why = traversability.validate();
  if (!why.empty()) return "traversability." + why;
  std::ostringstream out;
  if (!(unknown_cost_factor >= 1.0 && std::isfinite(unknown_cost_factor)))
    out << "unknown_cost_factor: must be >= 1 and finite, got " << unknown_cost_factor;
  return out.str();
}

AStarPlanner::AStarPlanner(AStarConfig config) : config_(validated(config, "AStarConfig")) {}

AStarResult AStarPlanner::plan(const Grid2D& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  AStarResult result;
  const CellTraversability& rule = config_.traversability;
  if (const PlanStatus endpoints = endpointStatus(grid, rule, start, goal); endpoints != PlanStatus::kSuccess) {
    result.status = endpoints;
    return result;
  }
  const Eigen::Vector2i start_cell = grid.cellOf(start);
  const Eigen::Vector2i goal_cell = grid.cellOf(goal);

  const int width = grid.width;
  const size_t cells = grid.size();
  if (g_.size() != cells) {
    g_.assign(cells, 0.0f);
    parent_.assign(cells, -1);
    seen_.assign(cells, 0);
    closed_.assign(cells, 0);
    search_id_ = 0;
  }
  if (++search_id_ == 0) {  // the stamps wrapped around: start afresh
    std::fill(seen_.begin(), seen_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    search_id_ = 1;
  }
  const uint32_t id = search_id_;
  const int start_index = grid.index(start_cell), goal_index = grid.index(goal_cell);
  const int gx = goal_cell.x(), gy = goal_cell.y();
  const float unknown_factor = static_cast<float>(config_.unknown_cost_factor);
  const auto free_at = [&](int x, int y) { return grid.inBounds(x, y) && rule.isFree(grid.cells[grid.index(x, y)]); };
  const auto heap_order = [](const OpenEntry& a, const OpenEntry& b) {  // std heaps are max-heaps
    return a.f > b.f || (a.f == b.f && a.h > b.h);
  };

  heap_.clear();
  g_[start_index] = 0.0f;
  parent_[start_index] = -1;
  seen_[start_index] = id;
  const float h0 = octile(gx - start_cell.x(), gy - start_cell.y());
  heap_.push_back({h0, h0, start_index});

  // Neighbour offsets: 4 straight then 4 diagonal.
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  bool found = false;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), heap_order);
    const OpenEntry top = heap_.back();
    heap_.pop_back();
    const int current = top.cell;
    if (closed_[current] == id) continue;  // a stale entry: the cell was reached cheaper before
    closed_[current] = id;
    ++result.expanded_nodes;
    if (current == goal_index) {
      found = true;
      break;
    }
    const int cx = current % width, cy = current / width;
    const float g_current = g_[current];
    for (int k = 0; k < 8; ++k) {
      const int nx = cx + kDx[k], ny = cy + kDy[k];
      if (!free_at(nx, ny)) continue;
      const bool diagonal = k >= 4;
      if (diagonal && !config_.allow_diagonal_corner_cutting && !(free_at(cx + kDx[k], cy) && free_at(cx, cy + kDy[k])))
        continue;
      const int next = ny * width + nx;
      if (closed_[next] == id) continue;
      float step = diagonal ? kSqrt2 : 1.0f;
      if (grid.cells[next] < 0) step *= unknown_factor;
      const float g_next = g_current + step;
      if (seen_[next] == id && g_[next] <= g_next) continue;
      seen_[next] = id;
      g_[next] = g_next;
      parent_[next] = current;
      const float h = octile(gx - nx, gy - ny);
      heap_.push_back({g_next + h * kTieBreak, h, next});
      std::push_heap(heap_.begin(), heap_.end(), heap_order);
    }
  }
  if (!found) {
    result.status = PlanStatus::kNoPath;
    return result;
  }

  result.status = PlanStatus::kSuccess;
  result.cost = g_[goal_index];
  std::vector<int> cells_on_path;
  for (int c = goal_index; c != -1; c = parent_[c]) cells_on_path.push_back(c);
  std::reverse(cells_on_path.begin(), cells_on_path.end());
  result.path.reserve(cells_on_path.size() + 1);
  result.path.push_back(start);
  for (size_t i = 1; i + 1 < cells_on_path.size(); ++i) result.path.push_back(grid.cellCenter(cells_on_path[i]));
  result.path.push_back(goal);
  return result;
}

}  // namespace wheelchair_nav
