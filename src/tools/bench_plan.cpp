// Benchmark of path planning on a 2-D grid (paper V-C: A* [29] plus a path smoother [30]),
// against OMPL's RRT*. One thread.
//
//   bench_plan [--seed S] [--pairs N] [--rrt-time T] [--inflation R] [--boxes B]
//              [--cylinders C] [--min-distance D] [--detour-pairs 0|1] [--spacing W] [--json F]
//
// Map: a 10 x 10 m grid at 5 cm with seeded random clutter (default 20 boxes of 0.3-1.2 m
// and 12 cylinders of r 0.1-0.4 m, see ClutterConfig), footprints rasterised (every cell a
// footprint overlaps) and inflated by R (default 0.45 m: footprint radius plus margin).
// N (default 100) random start/goal pairs on free cells at least D (default 3 m) apart and,
// by default, with the straight segment between them blocked (no trivial queries). Per pair:
// A* (8-connected, octile), then PathSmoother (OMPL shortcutting + B-spline, exact grid
// checks, waypoints thinned to W = 0.5 m), and RRT* with a time limit T (default 0.25 s)
// on the same grid. Prints and writes times (median/p95, wall and thread CPU), path lengths
// (median), and clearance: the exact distance of the path (sampled every 1 cm) to the true
// obstacle footprints, guaranteed >= R minus a cell diagonal.
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "wheelchair_nav/common/command_line.hpp"
#include "wheelchair_nav/common/json_writer.hpp"
#include "wheelchair_nav/common/percentile.hpp"
#include "wheelchair_nav/common/thread_cpu_time.hpp"
#include "wheelchair_nav/planning/astar_planner.hpp"
#include "wheelchair_nav/mapping/grid2d.hpp"
#include "wheelchair_nav/mapping/grid_inflator.hpp"
#include "wheelchair_nav/planning/grid_path_check.hpp"
#include "wheelchair_nav/planning/path_smoother.hpp"
#include "wheelchair_nav/simulation/random_clutter.hpp"
#include "wheelchair_nav/planning/rrt_star_planner.hpp"
#include "wheelchair_nav/simulation/world_footprints.hpp"

using namespace wheelchair_nav;

namespace {

constexpr double kTargetMs = 50.0;          // A* + smoothing, median
constexpr double kClearanceStep = 0.01;     // m between clearance samples along a path

struct Options {
  uint64_t seed = 1;
  int pairs = 100;
  double rrt_time = 0.25;
  double inflation = 0.45;
  int boxes = 20;
  int cylinders = 12;
  double min_distance = 3.0;
  bool detour_pairs = true;  ///< only pairs whose straight segment is blocked
  double spacing = 0.5;      ///< PathSmootherConfig::waypoint_spacing
  std::string json_path = "results/plan.json";
};

Options parseOptions(int argc, char** argv) {
  Options options;
  CommandLine("bench_plan",
              "usage: bench_plan [--seed S] [--pairs N] [--rrt-time T] [--inflation R] [--boxes B]\n"
              "                  [--cylinders C] [--min-distance D] [--detour-pairs 0|1] [--spacing W] [--json F]\n")
      .option("--json", options.json_path)
      .number("--seed", 0, 1e9, options.seed)
      .number("--pairs", 1, 100000, options.pairs)
      .number("--rrt-time", 0.001, 60.0, options.rrt_time)
      .number("--inflation", 0.0, 2.0, options.inflation)
      .number("--boxes", 0, 1000, options.boxes)
      .number("--cylinders", 0, 1000, options.cylinders)
      .number("--min-distance", 0.0, 14.0, options.min_distance)
      .number("--detour-pairs", 0, 1, options.detour_pairs)
      .number("--spacing", 0.0, 10.0, options.spacing)
      .parseOrExit(argc, argv);
  return options;
}

double nowMs() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double minimum(const std::vector<double>& values) {
  return values.empty() ? std::numeric_limits<double>::quiet_NaN() : *std::min_element(values.begin(), values.end());
}

/// Smallest distance of the polyline (sampled every kClearanceStep) to the world's footprints.
double pathClearance(const World& world, const std::vector<Eigen::Vector2d>& path) {
  double clearance = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < path.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil((path[i] - path[i - 1]).norm() / kClearanceStep)));
    for (int k = 0; k <= n; ++k)
      clearance = std::min(clearance, footprintClearance(world, path[i - 1] + (path[i] - path[i - 1]) * (double(k) / n)));
  }
  return clearance;
}

/// Per-planner figures over the pairs it solved.
struct Figures {
  int success = 0;
  std::vector<double> wall_ms, cpu_ms, length_m, clearance_m, waypoints;
};

/// The common figures, then `extra`'s members.
JsonObject json(const Figures& f, const std::vector<std::pair<std::string, JsonValue>>& extra) {
  JsonObject o;
  o.add("success", f.success)
      .add("ms_p50", JsonValue::fixed(percentile(f.wall_ms, 0.5), 4))
      .add("ms_p95", JsonValue::fixed(percentile(f.wall_ms, 0.95), 4))
      .add("cpu_ms_p50", JsonValue::fixed(percentile(f.cpu_ms, 0.5), 4))
      .add("cpu_ms_p95", JsonValue::fixed(percentile(f.cpu_ms, 0.95), 4))
      .add("length_m", JsonValue::fixed(percentile(f.length_m, 0.5), 4))
      .add("min_clearance_m", JsonValue::fixed(minimum(f.clearance_m), 4))
      .add("clearance_p50_m", JsonValue::fixed(percentile(f.clearance_m, 0.5), 4))
      .add("waypoints_p50", JsonValue::fixed(percentile(f.waypoints, 0.5), 0));
  for (const auto& [key, value] : extra) o.add(key, value);
  return o;
}

void print(const char* name, const Figures& f, int pairs) {
  std::printf("%-15s %4d/%-4d %9.2f %9.2f %9.2f %9.2f %9.3f %9.3f %9.3f %6.0f\n", name, f.success, pairs,
              percentile(f.wall_ms, 0.5), percentile(f.wall_ms, 0.95), percentile(f.cpu_ms, 0.5),
              percentile(f.cpu_ms, 0.95), percentile(f.length_m, 0.5), minimum(f.clearance_m),
              percentile(f.clearance_m, 0.5), percentile(f.waypoints, 0.5));
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parseOptions(argc, argv);
  ompl::RNG::setSeed(options.seed);  // before any OMPL sampler exists: reproducible shortcuts and trees
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

  ClutterConfig clutter;
  clutter.boxes = options.boxes;
  clutter.cylinders = options.cylinders;
  const World world = randomClutterWorld(clutter, options.seed);
  Grid2D obstacles(200, 200, 0.05, Eigen::Vector2d(0.0, 0.0), Grid2D::kFree);
  rasterizeFootprints(world, obstacles);
  GridInflationConfig inflation;
  inflation.inflation_radius = options.inflation;
  const Grid2D grid = GridInflator(inflation).inflate(obstacles);
  const long free_cells = std::count(grid.cells.begin(), grid.cells.end(), Grid2D::kFree);

  // Start/goal pairs on free cells (anywhere inside them), far enough apart.
  std::mt19937_64 rng(options.seed * 1000003ULL + 17);
  std::uniform_int_distribution<int> any_cell(0, static_cast<int>(grid.size()) - 1);
  std::uniform_real_distribution<double> offset(-0.5, 0.5);
  const auto random_free_point = [&]() {
    for (;;) {
      const int i = any_cell(rng);
      if (grid.cells[i] == Grid2D::kFree)
        return Eigen::Vector2d(grid.cellCenter(i) + 0.98 * grid.resolution * Eigen::Vector2d(offset(rng), offset(rng)));
    }
  };
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> pairs;
  while (static_cast<int>(pairs.size()) < options.pairs) {
    const Eigen::Vector2d a = random_free_point(), b = random_free_point();
    if ((a - b).norm() < options.min_distance) continue;
    if (options.detour_pairs && segmentIsFree(grid, CellTraversability{}, a, b)) continue;
    pairs.emplace_back(a, b);
  }

  AStarPlanner astar(AStarConfig{});
  PathSmootherConfig smoother_config;
  smoother_config.waypoint_spacing = options.spacing;
  const PathSmoother smoother(smoother_config);
  RrtStarConfig rrt_config;
  rrt_config.time_limit = options.rrt_time;
  const RrtStarPlanner rrt_star(rrt_config);

  Figures astar_figures, smoothed_figures, smooth_only, rrt_figures;
  std::vector<double> expanded, first_solution_ms, rrt_over_smoothed;
  int stages[3] = {0, 0, 0}, no_path = 0, rrt_no_path_where_astar_found = 0, invalid = 0;
  for (const auto& [start, goal] : pairs) {
    const double w0 = nowMs(), c0 = threadCpuMs();
    const AStarResult plan = astar.plan(grid, start, goal);
    const double w1 = nowMs(), c1 = threadCpuMs();
    if (plan.status == PlanStatus::kSuccess) {
      const SmoothedPath smooth = smoother.smooth(grid, plan.path);
      const double w2 = nowMs(), c2 = threadCpuMs();
      astar_figures.success++;
      astar_figures.wall_ms.push_back(w1 - w0);
      astar_figures.cpu_ms.push_back(c1 - c0);
      astar_figures.length_m.push_back(pathLength(plan.path));
      astar_figures.clearance_m.push_back(pathClearance(world, plan.path));
      astar_figures.waypoints.push_back(static_cast<double>(plan.path.size()));
      expanded.push_back(static_cast<double>(plan.expanded_nodes));
      smoothed_figures.success++;
      smoothed_figures.wall_ms.push_back(w2 - w0);
      smoothed_figures.cpu_ms.push_back(c2 - c0);
      smoothed_figures.length_m.push_back(smooth.length);
      smoothed_figures.clearance_m.push_back(pathClearance(world, smooth.waypoints));
      smoothed_figures.waypoints.push_back(static_cast<double>(smooth.waypoints.size()));
      smooth_only.wall_ms.push_back(w2 - w1);
      smooth_only.cpu_ms.push_back(c2 - c1);
      stages[static_cast<int>(smooth.stage)]++;
    } else if (plan.status == PlanStatus::kNoPath) {
      ++no_path;
    } else {
      ++invalid;  // cannot happen with pairs drawn on free cells; counted to be sure
    }

    const double c3 = threadCpuMs();
    const RrtStarResult rrt = rrt_star.plan(grid, start, goal);
    const double c4 = threadCpuMs();
    if (rrt.status == PlanStatus::kSuccess) {
      rrt_figures.success++;
      rrt_figures.wall_ms.push_back(1e3 * rrt.solve_time);
      rrt_figures.cpu_ms.push_back(c4 - c3);
      rrt_figures.length_m.push_back(pathLength(rrt.path));
      rrt_figures.clearance_m.push_back(pathClearance(world, rrt.path));
      rrt_figures.waypoints.push_back(static_cast<double>(rrt.path.size()));
      first_solution_ms.push_back(1e3 * rrt.first_solution_time);
      if (plan.status == PlanStatus::kSuccess) rrt_over_smoothed.push_back(pathLength(rrt.path) / smoothed_figures.length_m.back());
    } else if (plan.status == PlanStatus::kSuccess) {
      ++rrt_no_path_where_astar_found;
    }
  }

  const int n = options.pairs;
  const double smoothed_p50 = percentile(smoothed_figures.cpu_ms, 0.5);
  // Obstacle cells hold every footprint point and free cell centres are > R from obstacle
  // cell centres; a path point lies in a free cell (the exact segment check), up to half a
  // diagonal from its centre: clearance >= R - one cell diagonal.
  const double clearance_floor = options.inflation - std::sqrt(2.0) * grid.resolution;
  std::printf("map: 10 x 10 m at 5 cm, seed %llu: %d boxes, %d cylinders, inflated by %.2f m; %.1f %% of cells free\n",
              static_cast<unsigned long long>(options.seed), options.boxes, options.cylinders, options.inflation,
              100.0 * free_cells / grid.size());
  std::printf("%d start/goal pairs >= %.1f m apart%s; A* no path: %d; RRT* %.3f s time limit; waypoint spacing %.2f m\n",
              n, options.min_distance, options.detour_pairs ? ", straight segment blocked" : "", no_path,
              options.rrt_time, options.spacing);
  std::printf("planner         solved    ms p50    ms p95   cpu p50   cpu p95 length m  min clr  clr p50  wpts\n");
  print("A*", astar_figures, n);
  print("A*+smoothing", smoothed_figures, n);
  print("RRT*", rrt_figures, n);
  std::printf("smoothing alone: median %.2f ms, p95 %.2f ms (cpu); result stage: %d B-spline, %d shortcut only, %d input\n",
              percentile(smooth_only.cpu_ms, 0.5), percentile(smooth_only.cpu_ms, 0.95), stages[0], stages[1], stages[2]);
  std::printf("A* expanded nodes: median %.0f, p95 %.0f\n", percentile(expanded, 0.5), percentile(expanded, 0.95));
  std::printf("RRT*: first solution after median %.1f ms; length / smoothed A* length: median %.3f; "
              "no solution where A* found one: %d\n",
              percentile(first_solution_ms, 0.5), percentile(rrt_over_smoothed, 0.5), rrt_no_path_where_astar_found);
  std::printf("clearance to the true footprints (sampled every %.0f cm) is guaranteed >= %.3f m (inflation - a cell "
              "diagonal)\n", 100.0 * kClearanceStep, clearance_floor);
  std::printf("target: A*+smoothing median <= %.0f ms on one core: %s (%.2f ms cpu)\n", kTargetMs,
              smoothed_p50 <= kTargetMs ? "met" : "NOT met", smoothed_p50);

  if (!options.json_path.empty()) {
    JsonObject success;
    success.add("astar", astar_figures.success)
        .add("astar_smoothed", smoothed_figures.success)
        .add("rrt_star", rrt_figures.success);
    JsonObject out;
    out.add("seed", options.seed)
        .add("pairs", n)
        .add("success", success)
        .add("no_path", no_path)
        .add("inflation_m", JsonValue::fixed(options.inflation, 3))
        .add("free_fraction", JsonValue::fixed(static_cast<double>(free_cells) / grid.size(), 4))
        .add("rrt_time_limit_s", JsonValue::fixed(options.rrt_time, 3))
        .add("target_ms_p50", JsonValue::fixed(kTargetMs, 1))
        .add("target_met", smoothed_p50 <= kTargetMs)
        .add("clearance_floor_m", JsonValue::fixed(clearance_floor, 4))
        .add("astar", json(astar_figures, {{"expanded_p50", JsonValue::fixed(percentile(expanded, 0.5), 0)}}))
        .add("astar_smoothed", json(smoothed_figures, {{"smoothing_cpu_ms_p50", JsonValue::fixed(percentile(smooth_only.cpu_ms, 0.5), 4)},
                                                       {"stage_bspline", stages[0]},
                                                       {"stage_shortcut", stages[1]},
                                                       {"stage_input", stages[2]}}))
        .add("rrt_star", json(rrt_figures, {{"first_solution_ms_p50", JsonValue::fixed(percentile(first_solution_ms, 0.5), 3)},
                                            {"length_over_astar_smoothed_p50",
                                             JsonValue::fixed(percentile(rrt_over_smoothed, 0.5), 4)}}));
    if (!writeJsonFileOrReport("bench_plan", options.json_path, out, true)) return 1;
  }
  return 0;
}
