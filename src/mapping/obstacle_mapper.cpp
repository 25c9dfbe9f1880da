#include "wheelchair_nav/mapping/obstacle_mapper.hpp"

#include <octomap/OcTree.h>
#include <octomap/Pointcloud.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "wheelchair_nav/common/validated.hpp"

namespace wheelchair_nav {

namespace {

bool isProbability(double p) { return p > 0.0 && p < 1.0; }

}  // namespace

std::string ObstacleMapperConfig::validate() const {
  std::ostringstream why;
  if (!(resolution >= 1e-3 && resolution <= 10.0)) why << "resolution: must be in [0.001, 10] m, got " << resolution;
  else if (std::isnan(max_range)) why << "max_range: must not be NaN";
  else if (!(prob_hit > 0.5 && prob_hit < 1.0)) why << "prob_hit: must be in (0.5, 1), got " << prob_hit;
  else if (!(prob_miss > 0.0 && prob_miss < 0.5)) why << "prob_miss: must be in (0, 0.5), got " << prob_miss;
  else if (!isProbability(clamping_min)) why << "clamping_min: must be in (0, 1), got " << clamping_min;
  else if (!(isProbability(clamping_max) && clamping_max > clamping_min))
    why << "clamping_max: must be in (clamping_min, 1), got " << clamping_max;
  return why.str();
}

ObstacleMapper::ObstacleMapper(ObstacleMapperConfig config)
    : config_(validated(config, "ObstacleMapperConfig")), scan_(std::make_unique<octomap::Pointcloud>()) {
  clear();
}

ObstacleMapper::~ObstacleMapper() = default;

void ObstacleMapper::clear() {
  last_bounds_.setEmpty();
  tree_ = std::make_unique<octomap::OcTree>(config_.resolution);
  setSensorModel(*tree_);
}

void ObstacleMapper::setSensorModel(octomap::OcTree& tree) const {
  tree.setProbHit(config_.prob_hit);
  tree.setProbMiss(config_.prob_miss);
  tree.setClampingThresMin(config_.clamping_min);
  tree.setClampingThresMax(config_.clamping_max);
}

std::string ObstacleMapper::load(const std::string& path) {
  auto tree = std::make_unique<octomap::OcTree>(config_.resolution);
  if (!tree->readBinary(path)) return "cannot read an OctoMap binary (.bt) from '" + path + "'";
  if (std::abs(tree->getResolution() - config_.resolution) > 1e-9 * config_.resolution) {
    std::ostringstream why;
    why << "'" << path << "' has " << tree->getResolution() << " m voxels, the mapper " << config_.resolution << " m";
    return why.str();
  }
  setSensorModel(*tree);  // the file keeps the occupancy, this mapper's sensor model updates it
  tree_ = std::move(tree);
  last_bounds_.setEmpty();
  return "";
}

Eigen::AlignedBox3f ObstacleMapper::knownBounds() const {
  Eigen::AlignedBox3f box;
  if (tree_->size() == 0) return box;
  const octomap::OcTree& tree = *tree_;
  double x0, y0, z0, x1, y1, z1;
  tree.getMetricMin(x0, y0, z0);
  tree.getMetricMax(x1, y1, z1);
  box.extend(Eigen::Vector3f(static_cast<float>(x0), static_cast<float>(y0), static_cast<float>(z0)));
  box.extend(Eigen::Vector3f(static_cast<float>(x1), static_cast<float>(y1), static_cast<float>(z1)));
  return box;
}

size_t ObstacleMapper::insertCloud(const std::vector<Eigen::Vector3f>& points_in_map,
                                   const Eigen::Vector3f& sensor_origin) {
  scan_->clear();
  scan_->reserve(points_in_map.size());
  for (const Eigen::Vector3f& p : points_in_map)
    if (p.allFinite()) scan_->push_back(p.x(), p.y(), p.z());
  return insertBuffered(sensor_origin);
}

size_t ObstacleMapper::insertCloud(const Eigen::Matrix3Xf& points_in_map, const Eigen::Vector3f& sensor_origin) {
  scan_->clear();
  scan_->reserve(static_cast<size_t>(points_in_map.cols()));
  for (Eigen::Index i = 0; i < points_in_map.cols(); ++i) {
    const auto p = points_in_map.col(i);
    if (p.allFinite()) scan_->push_back(p.x(), p.y(), p.z());
  }
  return insertBuffered(sensor_origin);
}

size_t ObstacleMapper::insertBuffered(const Eigen::Vector3f& sensor_origin) {
  if (!sensor_origin.allFinite()) throw std::invalid_argument("ObstacleMapper::insertCloud: sensor_origin must be finite");
  last_bounds_.setEmpty();
  if (scan_->size() == 0) return 0;
  const double max_range = config_.max_range > 0.0 ? config_.max_range : -1.0;
  last_bounds_.extend(sensor_origin);
  const float range = static_cast<float>(max_range);
  const float range2 = range > 0.0f ? range * range : std::numeric_limits<float>::infinity();
  for (const octomap::point3d& p : *scan_) {
    Eigen::Vector3f end(p.x(), p.y(), p.z());
    const float distance2 = (end - sensor_origin).squaredNorm();
    if (distance2 > range2) end = sensor_origin + (end - sensor_origin) * (range / std::sqrt(distance2));
    last_bounds_.extend(end);
  }
  const float pad = static_cast<float>(config_.resolution);
  last_bounds_.min().array() -= pad;
  last_bounds_.max().array() += pad;
  tree_->insertPointCloud(*scan_, octomap::point3d(sensor_origin.x(), sensor_origin.y(), sensor_origin.z()), max_range,
                          /*lazy_eval=*/false, config_.discretize);
  return scan_->size();
}

}  // namespace wheelchair_nav
