// Benchmark of the obstacle map update (paper V-C): one simulated 640x480 Kinect cloud into
// the OctoMap by ray casting, then the projection of the chair's height band to the inflated
// 2-D grid of the whole lab. One thread.
//
//   bench_map [--world F] [--platform F] [--frames N] [--stride S] [--discretize 0|1]
//             [--incremental 0|1] [--max-range M] [--resolution R] [--json F]
//
// The obstacle camera (config/platform_paper.yaml's obstacle_camera mount, 0.8 m high,
// pitched 20 deg down) rides along both 2 x 2 m square loops (turns in place included);
// N frames (default 150) spread evenly over them. Per frame: the depth image is back-projected
// to map-frame points (not timed: depth_image_proc does it in the ROS pipeline), inserted
// (timed), and the grid re-projected where the rays reached and re-inflated (timed). Prints
// median and p95 of both and of their sum, wall-clock and thread CPU time (the machine may be
// shared: CPU time is the cost on one core), and how well the final grid matches the world.
//
// Full-resolution ray casting of every pixel at 5 cm costs ~40 ms per cloud here, so the
// defaults take three measures, each switchable:
//   --discretize 1   OctoMap's discretize: one ray per end-point voxel instead of per point;
//   --stride 2       every 2nd pixel of every 2nd row: points stay < 1.4 cm apart at 3.5 m,
//                    well under a voxel, so no surface voxel is lost;
//   --max-range 3.5  the mapper's default (see ObstacleMapperConfig::max_range);
// and the projection is incremental (--incremental 0: whole grid every frame, ~13 ms).
#include <Eigen/Geometry>
#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "wheelchair_nav/common/command_line.hpp"
#include "wheelchair_nav/common/json_writer.hpp"
#include "wheelchair_nav/common/yaml_param_reader.hpp"
#include "wheelchair_nav/mapping/obstacle_mapper_config_reader.hpp"
#include "wheelchair_nav/common/percentile.hpp"
#include "wheelchair_nav/common/thread_cpu_time.hpp"
#include "wheelchair_nav/evaluation/square_loop_path.hpp"
#include "wheelchair_nav/mapping/obstacle_mapper.hpp"
#include "wheelchair_nav/mapping/octomap_grid_projector.hpp"
#include "wheelchair_nav/simulation/platform_model.hpp"
#include "wheelchair_nav/simulation/simulated_kinect.hpp"
#include "wheelchair_nav/simulation/triangle_mesh.hpp"
#include "wheelchair_nav/simulation/world.hpp"
#include "wheelchair_nav/simulation/world_footprints.hpp"
#include "wheelchair_nav/ros/common/package_directory.hpp"

using namespace wheelchair_nav;

namespace {

constexpr double kTurnCostMetresPerRad = 0.5;  // how turns in place share the frames with driving
constexpr double kTargetMedianMs = 30.0;

struct Options {
  std::string world_path;     // default: the package's worlds/mocap_lab.yaml
  std::string platform_path;  // default: the package's config/platform_paper.yaml
  int frames = 150;
  // Defaults: the measures that bring a full 640x480 cloud to the target (see the header).
  int stride = 2;
  bool discretize = true;
  bool incremental = true;
  double max_range = ObstacleMapperConfig{}.max_range;
  double resolution = 0.05;
  std::string json_path = "results/map.json";
};

Options parseOptions(int argc, char** argv) {
  Options options;
  const std::string package = packageDirectoryOrExit("bench_map");
  options.world_path = package + "/worlds/mocap_lab.yaml";
  options.platform_path = package + "/config/platform_paper.yaml";
  CommandLine("bench_map",
              "usage: bench_map [--world F] [--platform F] [--frames N] [--stride S] [--discretize 0|1]\n"
              "                 [--incremental 0|1] [--max-range M] [--resolution R] [--json F]\n")
      .option("--world", options.world_path)
      .option("--platform", options.platform_path)
      .option("--json", options.json_path)
      .number("--frames", 1, 100000, options.frames)
      .number("--stride", 1, 32, options.stride)
      .number("--discretize", 0, 1, options.discretize)
      .number("--incremental", 0, 1, options.incremental)
      .number("--max-range", 0.5, 100.0, options.max_range)
      .number("--resolution", 0.01, 1.0, options.resolution)
      .parseOrExit(argc, argv);
  return options;
}

/// Every stride-th pixel of every stride-th row with a return, in the map frame.
void depthToMapPoints(const std::vector<uint16_t>& depth_mm, const CameraIntrinsics& k, int stride,
                      const Eigen::Isometry3d& T_map_optical, std::vector<Eigen::Vector3f>& points) {
  points.clear();
  const Eigen::Matrix3f R = T_map_optical.linear().cast<float>();
  const Eigen::Vector3f t = T_map_optical.translation().cast<float>();
  for (int v = 0; v < k.height; v += stride)
    for (int u = 0; u < k.width; u += stride) {
      const uint16_t mm = depth_mm[static_cast<size_t>(v) * k.width + u];
      if (mm == 0) continue;
      const float z = 0.001f * mm;
      const Eigen::Vector3f p_optical(static_cast<float>((u - k.cx) / k.fx) * z, static_cast<float>((v - k.cy) / k.fy) * z, z);
      points.push_back(R * p_optical + t);
    }
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parseOptions(argc, argv);
  World world;
  PlatformModel platform;
  try {
    world = loadWorldYaml(options.world_path);
    platform = loadPlatformYaml(options.platform_path);
  } catch (const std::exception& e) {
    std::cerr << "bench_map: " << e.what() << "\n";
    return 1;
  }
  const auto mount = std::find_if(platform.cameras.begin(), platform.cameras.end(),
                                  [](const CameraMount& m) { return m.name == "obstacle_camera"; });
  if (mount == platform.cameras.end()) {
    std::cerr << "bench_map: " << options.platform_path << " has no obstacle_camera\n";
    return 1;
  }
  SimulatedKinect kinect(triangulateWorld(world), mount->intrinsics, mount->noise, mount->T_base_link, 42);
  const CameraIntrinsics& k = kinect.intrinsics();

  // The mapper as launched (config/obstacle_mapper.yaml), with the command line's values.
  const ObstacleMapperNodeConfig launched = readObstacleMapperNodeConfig(
      YamlParamReader(packageDirectoryOrExit("bench_map") + "/config/obstacle_mapper.yaml"));
  ObstacleMapperConfig mapper_config = launched.mapper;
  mapper_config.resolution = options.resolution;
  mapper_config.max_range = options.max_range;
  mapper_config.discretize = options.discretize;
  ObstacleMapper mapper(mapper_config);
  GridProjectionConfig projection = launched.projection;
  projection.resolution = options.resolution;
  const OctomapGridProjector projector(projection);
  // The lab's walls' outer faces: the grid the planner would get.
  const Eigen::Vector2d area_min(-3.05, -4.05), area_max(5.05, 4.05);

  const Pose2D start{world.start_pose.x(), world.start_pose.y(), world.start_pose.z()};
  using Clock = std::chrono::steady_clock;
  std::vector<double> insert_ms, project_ms, total_ms, insert_cpu_ms, project_cpu_ms, total_cpu_ms;
  std::vector<Eigen::Vector3f> points;
  points.reserve(static_cast<size_t>(k.width) * k.height);
  double points_sum = 0.0;
  ProjectedGrids grids;
  for (const Pose2D& p : sampleKeyframePath(bothSquareLoopsKeyframes(), options.frames, kTurnCostMetresPerRad)) {
    const Pose2D base = start * p;
    const std::vector<uint16_t>& depth = kinect.capture(base);
    const Eigen::Isometry3d T_map_optical = planarToIsometry(base) * kinect.baseToOptical();
    depthToMapPoints(depth, k, options.stride, T_map_optical, points);
    points_sum += static_cast<double>(points.size());
    const Clock::time_point t0 = Clock::now();
    const double c0 = threadCpuMs();
    mapper.insertCloud(points, T_map_optical.translation().cast<float>());
    const Clock::time_point t1 = Clock::now();
    const double c1 = threadCpuMs();
    if (!options.incremental || grids.occupancy.size() == 0) {
      grids = projector.project(mapper.tree(), area_min, area_max);
    } else {
      const Eigen::AlignedBox3f& changed = mapper.lastUpdateBounds();
      if (!changed.isEmpty())
        projector.update(mapper.tree(), grids, changed.min().head<2>().cast<double>(), changed.max().head<2>().cast<double>());
    }
    const Clock::time_point t2 = Clock::now();
    const double c2 = threadCpuMs();
    insert_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    project_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
    total_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t0).count());
    insert_cpu_ms.push_back(c1 - c0);
    project_cpu_ms.push_back(c2 - c1);
    total_cpu_ms.push_back(c2 - c0);
  }

  // Final grid against the truth: occupied cells far from every footprint are false obstacles;
  // footprint cells of objects reaching into the band that were never marked are misses (most
  // were simply never in view).
  int occupied = 0, free_cells = 0, unknown = 0, false_occupied = 0;
  for (int i = 0; i < static_cast<int>(grids.occupancy.size()); ++i) {
    const int8_t v = grids.occupancy.cells[i];
    if (v == Grid2D::kOccupied) {
      ++occupied;
      if (footprintClearance(world, grids.occupancy.cellCenter(i)) > 1.5 * options.resolution) ++false_occupied;
    } else if (v == Grid2D::kFree) {
      ++free_cells;
    } else {
      ++unknown;
    }
  }

  // The incrementally updated grid must equal a full projection of the final tree.
  const ProjectedGrids full = projector.project(mapper.tree(), area_min, area_max);
  const bool incremental_exact = full.occupancy.cells == grids.occupancy.cells && full.inflated.cells == grids.inflated.cells;

  struct Figure {
    const char* name;
    const std::vector<double>& wall;
    const std::vector<double>& cpu;
  };
  const Figure figures[] = {{"insert", insert_ms, insert_cpu_ms},
                            {"project", project_ms, project_cpu_ms},
                            {"total", total_ms, total_cpu_ms}};
  const int n = options.frames;
  const double mean_points = points_sum / n;
  const double total_cpu_p50 = percentile(total_cpu_ms, 0.5), total_p50 = percentile(total_ms, 0.5);
  std::printf("world '%s', obstacle_camera of %s, %d frames along both square loops\n", world.name.c_str(),
              options.platform_path.c_str(), n);
  std::printf("cloud: %dx%d Kinect, pixel stride %d, %.0f points with a return per frame (mean)\n", k.width, k.height,
              options.stride, mean_points);
  std::printf("octree: %.3f m voxels, insertPointCloud with ray casting, discretize=%s, max range %.1f m\n",
              options.resolution, options.discretize ? "on (one ray per end-point voxel)" : "off (one ray per point)",
              options.max_range);
  std::printf("grid: %dx%d cells of %.3f m, band z in (%.2f, %.2f) m, inflation %.2f m, %s\n", grids.occupancy.width,
              grids.occupancy.height, projection.resolution, projection.height_min, projection.height_max,
              projection.inflation_radius,
              options.incremental ? "re-projected where the cloud's rays reached, re-inflated whole"
                                  : "projected and inflated whole every frame");
  std::printf("per cloud [ms]           wall p50   wall p95    cpu p50    cpu p95\n");
  for (const Figure& f : figures)
    std::printf("  %-20s %10.2f %10.2f %10.2f %10.2f\n", f.name, percentile(f.wall, 0.5), percentile(f.wall, 0.95),
                percentile(f.cpu, 0.5), percentile(f.cpu, 0.95));
  std::printf("target: total median <= %.0f ms on one core: %s (thread CPU time %.2f ms; wall %.2f ms on this machine)\n",
              kTargetMedianMs, total_cpu_p50 <= kTargetMedianMs ? "met" : "NOT met", total_cpu_p50, total_p50);
  std::printf("final grid: %d occupied, %d free, %d unknown cells; %d occupied cells > %.3f m from any footprint; "
              "octree %zu nodes; incremental grid %s the full projection\n",
              occupied, free_cells, unknown, false_occupied, 1.5 * options.resolution, mapper.tree().size(),
              incremental_exact ? "equals" : "DIFFERS from");

  if (!options.json_path.empty()) {
    JsonObject json;
    json.add("frames", n)
        .add("stride", options.stride)
        .add("discretize", options.discretize)
        .add("incremental", options.incremental)
        .add("max_range_m", JsonValue::fixed(options.max_range, 2))
        .add("resolution_m", JsonValue::fixed(options.resolution, 3))
        .add("points_per_cloud", JsonValue::fixed(mean_points, 0));
    for (const Figure& f : figures) {
      JsonObject figure;
      figure.add("ms_p50", JsonValue::fixed(percentile(f.wall, 0.5), 3))
          .add("ms_p95", JsonValue::fixed(percentile(f.wall, 0.95), 3))
          .add("cpu_ms_p50", JsonValue::fixed(percentile(f.cpu, 0.5), 3))
          .add("cpu_ms_p95", JsonValue::fixed(percentile(f.cpu, 0.95), 3));
      json.add(f.name, figure);
    }
    JsonObject grid;
    grid.add("occupied", occupied).add("free", free_cells).add("unknown", unknown).add("false_occupied", false_occupied);
    json.add("target_ms_p50", JsonValue::fixed(kTargetMedianMs, 1))
        .add("target_met", total_cpu_p50 <= kTargetMedianMs)
        .add("incremental_equals_full", incremental_exact)
        .add("grid", grid);
    if (!writeJsonFileOrReport("bench_map", options.json_path, json)) return 1;
  }
  return 0;
}
