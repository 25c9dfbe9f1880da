#include "wheelchair_nav/ros/control/path_guard.hpp"

#include <tf2/utils.h>

#include <cstdio>
#include <exception>

#include "wheelchair_nav/ros/control/waypoints_from_path.hpp"

namespace wheelchair_nav {

namespace {
std::optional<Pose2D> latestTransform(const tf2_ros::Buffer& tf, const std::string& target, const std::string& source) {
  try {
    const geometry_msgs::Transform t = tf.lookupTransform(target, source, ros::Time(0)).transform;
    return Pose2D{t.translation.x, t.translation.y, tf2::getYaw(t.rotation)};
  } catch (const tf2::TransformException&) {
    return std::nullopt;  // not now: the next tick looks again
  }
}
}  // namespace

std::string PathGuard::watchClock(const ros::Time& now) {
  if (now.isZero()) return "";
  if (started_.isZero()) started_ = now;
  if (!stampedAhead(now.toSec(), started_.toSec(), StampFreshness().future_tolerance)) return "";
  char why[200];
  std::snprintf(why, sizeof why, "time went back %.3f s (a bag loop, a simulator restart?): paths stamped before %.3f are "
                "refused from now on", (started_ - now).toSec(), now.toSec());
  started_ = now;
  return why;
}

std::vector<Waypoint> PathGuard::accept(const nav_msgs::Path& path, const ros::Time& now, const tf2_ros::Buffer& tf,
                                        double transform_timeout, std::string* refused) const {
  refused->clear();
  if (path.poses.empty()) return {};
  *refused = pathAgeProblem(now.toSec(), path.header.stamp.toSec(), started_.toSec(), age_);
  if (!refused->empty()) return {};
  try {
    return waypointsInFrame(path, pose_frame_, tf, transform_timeout);
  } catch (const std::exception& e) {
    *refused = std::string("goal rejected: ") + e.what();
    return {};
  }
}

void PathGuard::driving(const nav_msgs::Path& path, const tf2_ros::Buffer& tf) {
  detector_.forget();
  jumped_.clear();
  path_frame_ = path.header.frame_id == pose_frame_ ? "" : path.header.frame_id;
  if (path_frame_.empty()) return;
  if (const std::optional<Pose2D> t = latestTransform(tf, pose_frame_, path_frame_)) detector_.observeTransform(*t);
}

const std::string& PathGuard::check(const Pose2D& pose, const ros::Time& stamp, const tf2_ros::Buffer& tf) {
  went_back_ = 0.0;
  if (!jumped_.empty()) return jumped_;
  jumped_ = detector_.observe(pose, stamp.toSec());
  went_back_ = detector_.timeWentBack();
  if (jumped_.empty() && !path_frame_.empty())
    if (const std::optional<Pose2D> t = latestTransform(tf, pose_frame_, path_frame_)) jumped_ = detector_.observeTransform(*t);
  return jumped_;
}

}  // namespace wheelchair_nav
