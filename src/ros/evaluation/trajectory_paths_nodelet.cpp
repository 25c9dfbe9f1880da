// Trajectories for rviz: each odometry topic (ground truth, encoder-only, ICP-updated) as a
// nav_msgs/Path on trajectory/<name>, thinned by distance and rotation (TrajectoryTrail),
// stamped with its latest pose; a looping bag starts the paths over. A path is in its
// odometry's frame, or in the frame an entry names ("encoder:odom:map"): the encoder-only
// estimate drawn as the encoder-only scheme takes it (odom = map, as at the start) rather than
// through today's map -> odom, which would move its start to wherever the correction puts it.
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <tf2/utils.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "wheelchair_nav/evaluation/trajectory_trail.hpp"
#include "wheelchair_nav/evaluation/trajectory_paths_config_reader.hpp"
#include "wheelchair_nav/ros/common/guarded_callback.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"

namespace wheelchair_nav {

class TrajectoryPathsNodelet : public nodelet::Nodelet {
 private:
  struct Trail {
    std::string name;
    std::string drawn_in;  // empty: the odometry's own frame
    std::unique_ptr<TrajectoryTrail> trail;
    std::string frame_id;
    ros::Time stamp;
    bool dirty = false;
    ros::Subscriber sub;
    ros::Publisher pub;
  };

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    config_ = readConfigOrFail(getPrivateNodeHandle(), "trajectory_paths", &readTrajectoryPathsConfig<ParamReader>);
    for (const auto& [name, topic, frame] : config_.trails) {
      auto t = std::make_unique<Trail>();
      t->name = name;
      t->drawn_in = frame;
      t->trail = std::make_unique<TrajectoryTrail>(config_.trail);
      Trail* raw = t.get();
      t->sub = nh.subscribe<nav_msgs::Odometry>(
          topic, 50, callbacks_.wrap(topic, [this, raw](const nav_msgs::Odometry::ConstPtr& m) { onOdom(*raw, *m); }));
      t->pub = nh.advertise<nav_msgs::Path>("trajectory/" + name, 1, true);
      trails_.push_back(std::move(t));
    }
    timer_ = callbacks_.timer(nh, "publish", ros::Duration(config_.publish_period), &TrajectoryPathsNodelet::onPublish, this);
    NODELET_INFO("trajectory_paths: %zu trajectories on trajectory/<name>", trails_.size());
  }

  void onOdom(Trail& t, const nav_msgs::Odometry& m) {
    const auto& p = m.pose.pose;
    std::lock_guard<std::mutex> lock(mutex_);
    const size_t restarts = t.trail->restarts();
    if (!t.trail->add({m.header.stamp.toSec(), Pose2D{p.position.x, p.position.y, tf2::getYaw(p.orientation)}})) {
      if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y))
        NODELET_WARN_THROTTLE(5.0, "trajectory_paths: non-finite pose on %s's topic ignored", t.name.c_str());
      return;
    }
    if (t.trail->restarts() != restarts)
      NODELET_WARN("trajectory_paths: time went back on %s (a looping bag?): path started over", t.name.c_str());
    t.frame_id = t.drawn_in.empty() ? m.header.frame_id : t.drawn_in;
    t.stamp = m.header.stamp;
    t.dirty = true;
  }

  void onPublish(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& t : trails_) {
      if (!t->dirty) continue;
      nav_msgs::Path path;
      path.header.frame_id = t->frame_id;
      path.header.stamp = t->stamp;
      path.poses.reserve(t->trail->poses().size());
      for (const StampedPose2D& s : t->trail->poses()) {
        geometry_msgs::PoseStamped ps;
        ps.header.frame_id = t->frame_id;
        ps.header.stamp = ros::Time(s.t);
        ps.pose.position.x = s.pose.x;
        ps.pose.position.y = s.pose.y;
        ps.pose.orientation.z = std::sin(0.5 * s.pose.yaw);
        ps.pose.orientation.w = std::cos(0.5 * s.pose.yaw);
        path.poses.push_back(ps);
      }
      t->pub.publish(path);
      t->dirty = false;
    }
  }

  TrajectoryPathsConfig config_;
  CallbackGuard callbacks_{"trajectory_paths"};
  std::mutex mutex_;
  std::vector<std::unique_ptr<Trail>> trails_;
  ros::Timer timer_;
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::TrajectoryPathsNodelet, nodelet::Nodelet)
