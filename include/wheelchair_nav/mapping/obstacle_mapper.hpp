#pragma once
// The obstacle Kinect's 3-D memory: an OctoMap occupancy octree updated with every cloud by
// ray casting, so that space seen through becomes free again when an obstacle moves away.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace octomap {
class OcTree;
class Pointcloud;
}

namespace wheelchair_nav {

struct ObstacleMapperConfig {
  double resolution = 0.05;  ///< octree voxel side [m]
  /// Rays are cast at most this far [m]: end points beyond it are not marked, the ray
  /// only clears up to it. <= 0: unlimited. 3.5 m: past it the Kinect v1's depth steps
  /// (z^2 / (f b) * 1/8 px) exceed 3.5 cm and its noise 1.7 cm, i.e. most of a 5 cm voxel,
  /// and the cleared volume (the cost of an update) grows with range^3; the chair (<= 0.6
  /// m/s) sees everything nearer again long before it gets there.
  double max_range = 3.5;
  // Sensor model (OctoMap's defaults).
  double prob_hit = 0.7;
  double prob_miss = 0.4;
  double clamping_min = 0.12;
  double clamping_max = 0.97;
  /// OctoMap's `discretize`: end points falling in one voxel share one ray (a 640 x 480
  /// Kinect cloud has ~10-30 points per 5 cm voxel at 1-3 m), a large speed-up for a
  /// difference only within a voxel.
  bool discretize = true;
  /// Empty when valid, else "name: why".
  std::string validate() const;
};

class ObstacleMapper {
 public:
  /// Throws std::invalid_argument naming the bad parameter.
  explicit ObstacleMapper(ObstacleMapperConfig config);
  ~ObstacleMapper();
  ObstacleMapper(const ObstacleMapper&) = delete;
  ObstacleMapper& operator=(const ObstacleMapper&) = delete;

  /// Integrates one cloud (points and origin in the map frame): each ray from the origin
  /// clears the voxels it crosses and marks its end voxel occupied (see max_range).
  /// Non-finite points are skipped. Returns the number of points inserted.
  size_t insertCloud(const std::vector<Eigen::Vector3f>& points_in_map, const Eigen::Vector3f& sensor_origin);
  /// Same, one point per column.
  size_t insertCloud(const Eigen::Matrix3Xf& points_in_map, const Eigen::Vector3f& sensor_origin);

  /// Forgets everything seen.
  void clear();

  /// Replaces the map by an OctoMap binary file (.bt, octomap's writeBinary, e.g. ~save_map's)
  /// of this mapper's resolution. Empty on success, else why (the map is then unchanged).
  std::string load(const std::string& path);

  /// Map-frame box of every leaf in the tree (known space, free or occupied); empty when the
  /// tree is. Walks the whole tree: for after a load, not per cloud (see lastUpdateBounds()).
  Eigen::AlignedBox3f knownBounds() const;

  /// Map-frame box holding every voxel the last insertCloud() may have changed (its rays,
  /// clipped at max_range, padded by a voxel); empty before the first or after an empty cloud.
  /// Feed its x, y to OctomapGridProjector::update() to re-project only that area.
  const Eigen::AlignedBox3f& lastUpdateBounds() const { return last_bounds_; }

  const octomap::OcTree& tree() const { return *tree_; }
  octomap::OcTree& tree() { return *tree_; }
  const ObstacleMapperConfig& config() const { return config_; }

 private:
  size_t insertBuffered(const Eigen::Vector3f& sensor_origin);
  void setSensorModel(octomap::OcTree& tree) const;

  ObstacleMapperConfig config_;
  std::unique_ptr<octomap::OcTree> tree_;
  std::unique_ptr<octomap::Pointcloud> scan_;  ///< reused between clouds
  Eigen::AlignedBox3f last_bounds_;
};

}  // namespace wheelchair_nav
