// Obstacle mapping (paper V-C): the obstacle Kinect's clouds go into an OctoMap in the map
// frame, placed through tf at each cloud's stamp (so the ICP-updated pose places obstacles),
// with ray casting clearing free space; a height band is projected into an occupancy grid and
// inflated by the chair's footprint for the planner. The grid grows with the mapped area (or
// rolls with the chair: grid_mode), up to max_grid_cells. Publishes both grids and the occupied
// voxels for rviz; ~save_map writes the OctoMap (.bt) and the grid as map_server's yaml + pgm;
// map_file starts from a saved OctoMap.
#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/nodelet.h>
#include <octomap/OcTree.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <wheelchair_nav/SaveMap.h>
#include <tf2_ros/buffer.h>
#include <visualization_msgs/MarkerArray.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <mutex>

#include "wheelchair_nav/mapping/grid_extent.hpp"
#include "wheelchair_nav/mapping/obstacle_mapper.hpp"
#include "wheelchair_nav/mapping/obstacle_mapper_config_reader.hpp"
#include "wheelchair_nav/mapping/octomap_grid_projector.hpp"
#include "wheelchair_nav/ros/sensors/cloud_points.hpp"
#include "wheelchair_nav/ros/sensors/cloud_validation.hpp"
#include "wheelchair_nav/ros/sensors/filtered_cloud_subscriber.hpp"
#include "wheelchair_nav/ros/mapping/grid_conversions.hpp"
#include "wheelchair_nav/common/rolling_window.hpp"
#include "wheelchair_nav/ros/common/guarded_callback.hpp"
#include "wheelchair_nav/ros/common/tf_listening.hpp"
#include "wheelchair_nav/ros/common/nodelet_diagnostics.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"
#include "wheelchair_nav/ros/common/static_transform_keeper.hpp"
#include "wheelchair_nav/ros/common/transform_conversions.hpp"

namespace wheelchair_nav {

class ObstacleMapperNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    config_ = readConfigOrFail(getPrivateNodeHandle(), "obstacle_mapper", &readObstacleMapperNodeConfig<ParamReader>);
    mapper_ = std::make_unique<ObstacleMapper>(config_.mapper);
    if (!config_.map_file.empty()) {
      const std::string why = mapper_->load(config_.map_file);
      if (!why.empty()) {
        NODELET_FATAL("obstacle_mapper: parameter map_file: %s", why.c_str());
        throw std::invalid_argument("obstacle_mapper: parameter map_file: " + why);
      }
    }
    projector_ = std::make_unique<OctomapGridProjector>(config_.projection);
    extent_policy_ = std::make_unique<GridExtentPolicy>(config_.extent);
    // The start extent, grown over a loaded map's known space (or the rolling window there).
    const Eigen::AlignedBox2d start(config_.map_min, config_.map_max);
    const Eigen::AlignedBox3f known = mapper_->knownBounds();
    const Eigen::AlignedBox2d known_xy = known.isEmpty() ? Eigen::AlignedBox2d()
        : Eigen::AlignedBox2d(known.min().head<2>().cast<double>(), known.max().head<2>().cast<double>());
    const Eigen::AlignedBox2d extent = config_.extent.mode == GridMode::kRolling || !known.isEmpty()
        ? extent_policy_->next(start, known_xy, start.center()) : start;
    grids_ = projector_->project(mapper_->tree(), extent.min(), extent.max());
    tf_ = std::make_unique<TfListening>(nh);
    static_keeper_ = std::make_unique<StaticTransformKeeper>(nh, tf_->buffer);
    occupancy_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("obstacle_map/occupancy", 1, true);
    inflated_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("obstacle_map/inflated", 1, true);
    voxels_pub_ = nh.advertise<visualization_msgs::MarkerArray>("obstacle_map/occupied_voxels", 1, true);
    save_srv_ = callbacks_.service(getPrivateNodeHandle(), "save_map", &ObstacleMapperNodelet::onSave, this);
    // Clouds wait in a tf2_ros::MessageFilter until map -> cloud frame covers their stamp: the
    // correction (map -> odom) lags the cloud by the ICP time, so a lookup right away would
    // extrapolate, and a blocking one would hold a manager thread (and deadlock in lockstep).
    // A drop may be reported before clouds_ is assigned: the report waits for it under mutex_.
    {
      std::lock_guard<std::mutex> lock(mutex_);
      clouds_ = std::make_unique<FilteredCloudSubscriber>(
          nh, "points", tf_->buffer, config_.map_frame, static_cast<uint32_t>(config_.tf_queue_size),
          config_.future_stamp_tolerance,
          callbacks_.wrap("points", [this](const sensor_msgs::PointCloud2::ConstPtr& msg) { onCloud(msg); }),
          callbacks_.wrap("points (dropped)", [this](const sensor_msgs::PointCloud2::ConstPtr& msg, const std::string& why) {
            std::lock_guard<std::mutex> lock(mutex_);
            NODELET_WARN_THROTTLE(5.0, "obstacle_mapper: cloud at %.3f in '%s' dropped: %s (%zu so far)",
                                  msg->header.stamp.toSec(), msg->header.frame_id.c_str(), why.c_str(), clouds_->dropped());
          }));
    }
    diagnostics_ = std::make_unique<NodeletDiagnostics>(nh, getPrivateNodeHandle(), getName());
    diagnostics_->add("obstacle mapper", [this](diagnostic_updater::DiagnosticStatusWrapper& s) { diagnose(s); });
    callbacks_.addTo(*diagnostics_);
    publish_timer_ = callbacks_.timer(nh, "publish", ros::Duration(config_.publish_period), &ObstacleMapperNodelet::onPublish, this);
    NODELET_INFO("obstacle_mapper: %.2f m voxels, band %.2f-%.2f m, inflation %.2f m, %s grid %dx%d at (%.2f, %.2f) "
                 "in %s (at most %lld cells)%s%s", config_.mapper.resolution, config_.projection.height_min,
                 config_.projection.height_max, config_.projection.inflation_radius, toString(config_.extent.mode),
                 grids_.inflated.width, grids_.inflated.height, grids_.inflated.origin.x(), grids_.inflated.origin.y(),
                 config_.map_frame.c_str(), config_.extent.max_cells, config_.map_file.empty() ? "" : ", from ",
                 config_.map_file.c_str());
  }

  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
    if (const std::string problem = cloudProblem(*msg); !problem.empty()) {
      NODELET_ERROR_THROTTLE(5.0, "obstacle_mapper: malformed cloud at %.3f ignored: %s", msg->header.stamp.toSec(),
                             problem.c_str());
      return;
    }
    Eigen::Isometry3d T_map_cloud;
    try {
      // The message filter let the cloud through once tf covered its stamp: no waiting here.
      T_map_cloud = toIsometry(tf_->buffer.lookupTransform(config_.map_frame, msg->header.frame_id, msg->header.stamp).transform);
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(2.0, "obstacle_mapper: cloud not placed (no %s -> %s at %.3f): %s", config_.map_frame.c_str(),
                            msg->header.frame_id.c_str(), msg->header.stamp.toSec(), e.what());
      return;
    }
    const auto start = std::chrono::steady_clock::now();
    const Eigen::Isometry3f T = T_map_cloud.cast<float>();
    const std::vector<Eigen::Vector3f> points = stridedFinitePoints(*msg, config_.stride, T);
    if (points.empty()) {
      NODELET_WARN_THROTTLE(5.0, "obstacle_mapper: cloud at %.3f has no finite point", msg->header.stamp.toSec());
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    mapper_->insertCloud(points, T.translation());
    const Eigen::AlignedBox3f& box = mapper_->lastUpdateBounds();
    if (!box.isEmpty()) {
      const Eigen::AlignedBox2d changed(box.min().head<2>().cast<double>(), box.max().head<2>().cast<double>());
      followExtent(changed, T.translation().head<2>().cast<double>());
      projector_->update(mapper_->tree(), grids_, changed.min(), changed.max());
    }
    stamp_ = msg->header.stamp;
    dirty_ = true;
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    update_ms_.add(ms);
    ++inserted_clouds_;
    NODELET_DEBUG_THROTTLE(5.0, "obstacle_mapper: %zu points in %.1f ms", points.size(), ms);
  }

  /// Re-makes the grids over a new extent when the mapped area left the current one (bounds) or
  /// the chair moved on (rolling).
  void followExtent(const Eigen::AlignedBox2d& changed, const Eigen::Vector2d& sensor) {
    const Eigen::AlignedBox2d current(grids_.occupancy.origin, grids_.occupancy.maxCorner());
    bool capped = false;
    const Eigen::AlignedBox2d next = extent_policy_->next(current, changed, sensor, &capped);
    constexpr double kSame = 1e-9;  // m: the policy returns the current extent itself when it serves
    if ((next.min() - current.min()).cwiseAbs().maxCoeff() < kSame && (next.max() - current.max()).cwiseAbs().maxCoeff() < kSame)
      return;
    const auto start = std::chrono::steady_clock::now();
    projector_->reframe(mapper_->tree(), grids_, next);
    ++reframes_;
    capped_ = capped;
    NODELET_INFO_THROTTLE(1.0, "obstacle_mapper: grid now %dx%d cells at (%.2f, %.2f) (%.1f ms)", grids_.occupancy.width,
                          grids_.occupancy.height, grids_.occupancy.origin.x(), grids_.occupancy.origin.y(),
                          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (capped)
      NODELET_WARN_THROTTLE(10.0, "obstacle_mapper: the mapped area needs more than max_grid_cells (%lld): the grid "
                            "keeps only a window around the chair (the OctoMap keeps everything)",
                            config_.extent.max_cells);
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    const double age = stamp_.isZero() ? -1.0 : (ros::Time::now() - stamp_).toSec();
    using diagnostic_msgs::DiagnosticStatus;
    if (stamp_.isZero()) s.summary(DiagnosticStatus::WARN, "no cloud inserted yet");
    else if (age > 1.0) {
      s.summaryf(DiagnosticStatus::WARN, "no cloud inserted for %.1f s: the map is not updated%s", age,
                 clouds_->dropNoteSince(stamp_).c_str());
    }
    else s.summary(DiagnosticStatus::OK, "mapping");
    s.add("clouds inserted", inserted_clouds_);
    s.add("clouds dropped before insertion", clouds_->dropped());
    s.add("last drop", clouds_->lastDrop());
    s.add("last inserted cloud age [s]", age);
    s.add("update p50 [ms]", update_ms_.percentile(0.5));
    s.add("update p95 [ms]", update_ms_.percentile(0.95));
    s.add("map frame", config_.map_frame);
    s.add("grid mode", std::string(toString(config_.extent.mode)));
    s.add("grid cells", std::to_string(grids_.occupancy.width) + " x " + std::to_string(grids_.occupancy.height));
    s.add("grid origin", std::to_string(grids_.occupancy.origin.x()) + ", " + std::to_string(grids_.occupancy.origin.y()));
    s.add("grid re-made", reframes_);
    s.add("grid capped by max_grid_cells", capped_);
  }

  void onPublish(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!dirty_ && published_once_) return;
    const ros::Time stamp = stamp_.isZero() ? ros::Time::now() : stamp_;
    occupancy_pub_.publish(toOccupancyGridMsg(grids_.occupancy, config_.map_frame, stamp));
    inflated_pub_.publish(toOccupancyGridMsg(grids_.inflated, config_.map_frame, stamp));
    if (voxels_pub_.getNumSubscribers() > 0) voxels_pub_.publish(occupiedVoxels(stamp));
    dirty_ = false;
    published_once_ = true;
  }

  /// Occupied leaves in the height band as one cube list, like octomap_server's.
  visualization_msgs::MarkerArray occupiedVoxels(const ros::Time& stamp) const {
    visualization_msgs::Marker m;
    m.header.frame_id = config_.map_frame;
    m.header.stamp = stamp;
    m.ns = "occupied";
    m.type = visualization_msgs::Marker::CUBE_LIST;
    m.scale.x = m.scale.y = m.scale.z = config_.mapper.resolution;
    m.color.r = 0.2f, m.color.g = 0.4f, m.color.b = 1.0f, m.color.a = 0.8f;
    m.pose.orientation.w = 1.0;
    const octomap::OcTree& tree = mapper_->tree();
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
      if (!tree.isNodeOccupied(*it) || it.getZ() < config_.projection.height_min) continue;
      geometry_msgs::Point p;
      p.x = it.getX(), p.y = it.getY(), p.z = it.getZ();
      m.points.push_back(p);
    }
    visualization_msgs::MarkerArray out;
    out.markers.push_back(m);
    return out;
  }

  bool onSave(SaveMap::Request& req, SaveMap::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::string prefix = req.prefix.empty() ? config_.save_prefix : req.prefix;
    // All three files or none (atomic); a bad prefix or a full disk is refused with the reason.
    try {
      res.message = "wrote " + saveObstacleMapFiles(mapper_->tree(), grids_.occupancy, prefix);
      res.success = true;
    } catch (const std::exception& e) {
      res.message = e.what();
      res.success = false;
    }
    if (res.success) NODELET_INFO("obstacle_mapper: %s", res.message.c_str());
    else NODELET_ERROR("obstacle_mapper: %s", res.message.c_str());
    return true;
  }

  ObstacleMapperNodeConfig config_;
  CallbackGuard callbacks_{"obstacle_mapper"};
  std::mutex mutex_;
  std::unique_ptr<ObstacleMapper> mapper_;
  std::unique_ptr<OctomapGridProjector> projector_;
  std::unique_ptr<GridExtentPolicy> extent_policy_;
  ProjectedGrids grids_;
  size_t reframes_ = 0;
  bool capped_ = false;
  ros::Time stamp_;
  bool dirty_ = false, published_once_ = false;
  std::unique_ptr<TfListening> tf_;  // the one tf2 buffer
  std::unique_ptr<StaticTransformKeeper> static_keeper_;
  ros::Publisher occupancy_pub_, inflated_pub_, voxels_pub_;
  ros::ServiceServer save_srv_;
  std::unique_ptr<FilteredCloudSubscriber> clouds_;
  size_t inserted_clouds_ = 0;
  RollingWindow update_ms_{100};
  std::unique_ptr<NodeletDiagnostics> diagnostics_;
  ros::Timer publish_timer_;
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::ObstacleMapperNodelet, nodelet::Nodelet)
