// The paper's obstacle-avoidance experiment (V-C/D): sends one goal to the planner, follows
// the chair by motion capture until the controller is done (or the planner fails, or time
// runs out), then writes the figures as one JSON object: goal_err_m (truth vs goal),
// min_clearance_m (truth footprint to the nearest object), collided, obstacle_map_err_m (the
// mapped obstacle's centre, fitted to its occupied cells with the known radius, vs the true
// one), plan_ms, replans; plus CSVs of the truth, the controller's pose, the commanded path and
// the mapped obstacle cells for the Fig. 9-style plot. Exits when done (launch: required).
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <array>
#include <cmath>
#include <mutex>
#include <sstream>

#include "wheelchair_nav/ControllerState.h"
#include "wheelchair_nav/common/atomic_file.hpp"
#include "wheelchair_nav/common/json_writer.hpp"
#include "wheelchair_nav/evaluation/circle_fit.hpp"
#include "wheelchair_nav/simulation/world.hpp"
#include "wheelchair_nav/simulation/world_footprints.hpp"
#include "wheelchair_nav/ros/common/driver_node.hpp"

namespace wheelchair_nav {

class AvoidDriver {
 public:
  AvoidDriver() : pnh_("~"), listener_(buffer_) {
    goal_ = {pnh_.param("goal_x", -2.5), pnh_.param("goal_y", 2.5)};
    goal_yaw_ = pnh_.param("goal_yaw", std::nan(""));
    obstacle_ = {pnh_.param("obstacle_x", -1.25), pnh_.param("obstacle_y", 1.25)};
    obstacle_radius_ = pnh_.param("obstacle_radius", 0.25);
    footprint_radius_ = pnh_.param("footprint_radius", 0.45);
    pose_frame_ = pnh_.param<std::string>("pose_frame", "map");
    base_frame_ = pnh_.param<std::string>("base_frame", "base_link");
    timeout_ = pnh_.param("timeout", 180.0);
    json_path_ = pnh_.param<std::string>("json", "");
    prefix_ = pnh_.param<std::string>("output_prefix", "");
    const std::string world_file = pnh_.param<std::string>("world_file", "");
    try {
      world_ = loadWorldYaml(world_file);
    } catch (const std::exception& e) {
      ROS_FATAL("avoid_driver: parameter world_file: %s", e.what());
      throw;
    }
    if (!(obstacle_radius_ > 0.0) || !(footprint_radius_ > 0.0) || !(timeout_ > 0.0))
      ROS_FATAL("avoid_driver: obstacle_radius, footprint_radius and timeout must be > 0");
    goal_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("move_base_simple/goal", 1, true);
    truth_sub_ = nh_.subscribe("ground_truth", 50, &AvoidDriver::onTruth, this);
    state_sub_ = nh_.subscribe("controller_state", 10, &AvoidDriver::onState, this);
    status_sub_ = nh_.subscribe("planner/status", 10, &AvoidDriver::onStatus, this);
    path_sub_ = nh_.subscribe("planned_path", 10, &AvoidDriver::onPath, this);
    grid_sub_ = nh_.subscribe("obstacle_map/occupancy", 1, &AvoidDriver::onGrid, this);
  }

  int run() {
    while (ros::ok() && !buffer_.canTransform(pose_frame_, base_frame_, ros::Time(0))) ros::Duration(0.05).sleep();
    while (ros::ok() && goal_pub_.getNumSubscribers() == 0) ros::Duration(0.05).sleep();
    ros::Duration(1.0).sleep();  // the map's first clouds, the controller at rest
    geometry_msgs::PoseStamped goal;
    goal.header.frame_id = pose_frame_;
    goal.header.stamp = ros::Time::now();
    goal.pose.position.x = goal_.x();
    goal.pose.position.y = goal_.y();
    if (std::isfinite(goal_yaw_)) {
      tf2::Quaternion q;
      q.setRPY(0, 0, goal_yaw_);
      goal.pose.orientation.x = q.x(), goal.pose.orientation.y = q.y(), goal.pose.orientation.z = q.z(), goal.pose.orientation.w = q.w();
    }
    const ros::Time start = ros::Time::now();
    goal_pub_.publish(goal);
    ROS_INFO("avoid_driver: goal (%.2f, %.2f) in %s", goal_.x(), goal_.y(), pose_frame_.c_str());
    bool reached = false;
    ros::Rate rate(10.0);
    while (ros::ok() && (ros::Time::now() - start).toSec() < timeout_) {
      recordPose();
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (failed_) break;
        if (done_after_goal_) {
          reached = true;
          break;
        }
      }
      rate.sleep();
    }
    ros::Duration(1.0).sleep();  // the last grid
    return write(reached, (ros::Time::now() - start).toSec());
  }

 private:
  void onTruth(const nav_msgs::Odometry::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    const Eigen::Vector2d p(m->pose.pose.position.x, m->pose.pose.position.y);
    truth_.push_back({m->header.stamp.toSec(), p.x(), p.y(), tf2::getYaw(m->pose.pose.orientation)});
    min_clearance_ = std::min(min_clearance_, footprintClearance(world_, p) - footprint_radius_);
  }

  void onState(const ControllerState::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (m->phase != "done" && m->phase != "idle") active_ = true;
    if (active_ && m->phase == "done") done_after_goal_ = true;
  }

  void onStatus(const std_msgs::String::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::string& s = m->data;
    if (s.rfind("failed", 0) == 0) {
      ROS_ERROR("avoid_driver: planner: %s", s.c_str());
      failed_ = true;
      return;
    }
    if (s.rfind("replanned", 0) == 0) ++replans_;
    const size_t comma = s.rfind(", ");
    if (comma != std::string::npos) plan_ms_.push_back(std::atof(s.c_str() + comma + 2));
  }

  void onPath(const nav_msgs::Path::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!m->poses.empty()) path_ = *m;
  }

  void onGrid(const nav_msgs::OccupancyGrid::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    grid_ = *m;
  }

  void recordPose() {
    try {
      const auto t = buffer_.lookupTransform(pose_frame_, base_frame_, ros::Time(0));
      std::lock_guard<std::mutex> lock(mutex_);
      estimate_.push_back({t.header.stamp.toSec(), t.transform.translation.x, t.transform.translation.y,
                           tf2::getYaw(t.transform.rotation)});
    } catch (const tf2::TransformException&) {
    }
  }

  int write(bool reached, double elapsed) {
    std::lock_guard<std::mutex> lock(mutex_);
    // The mapped obstacle: occupied cells near it (within its radius + 0.5 m).
    std::vector<Eigen::Vector2d> cells;
    const auto& info = grid_.info;
    for (uint32_t y = 0; y < info.height; ++y)
      for (uint32_t x = 0; x < info.width; ++x) {
        if (grid_.data[y * info.width + x] < 50) continue;
        const Eigen::Vector2d c(info.origin.position.x + (x + 0.5) * info.resolution,
                                info.origin.position.y + (y + 0.5) * info.resolution);
        if ((c - obstacle_).norm() < obstacle_radius_ + 0.5) cells.push_back(c);
      }
    double map_err = std::nan("");
    Eigen::Vector2d fitted = Eigen::Vector2d::Constant(std::nan(""));
    if (cells.size() >= 3) {
      fitted = fitCircleCentre(cells, obstacle_radius_, Eigen::Vector2d::Zero());
      map_err = (fitted - obstacle_).norm();
    }
    const bool have_truth = !truth_.empty();
    const double goal_err = have_truth ? std::hypot(truth_.back()[1] - goal_.x(), truth_.back()[2] - goal_.y()) : std::nan("");
    double plan_ms = plan_ms_.empty() ? std::nan("") : plan_ms_.front();
    const auto fixed = [](double v) { return JsonValue::fixed(v, 6); };  // as std::to_string, null when not finite
    JsonObject json;
    json.add("reached", reached)
        .add("goal_err_m", fixed(goal_err))
        .add("min_clearance_m", fixed(min_clearance_))
        .add("collided", min_clearance_ <= 0.0)
        .add("obstacle_map_err_m", fixed(map_err))
        .add("mapped_obstacle", JsonValue::array({fixed(fitted.x()), fixed(fitted.y())}))
        .add("obstacle_cells", cells.size())
        .add("plan_ms", fixed(plan_ms))
        .add("replans", replans_)
        .add("time_s", fixed(elapsed))
        .add("goal", JsonValue::array({JsonValue::number(goal_.x()), JsonValue::number(goal_.y())}))
        .add("obstacle", JsonValue::array({JsonValue::number(obstacle_.x()), JsonValue::number(obstacle_.y()),
                                           JsonValue::number(obstacle_radius_)}));
    bool written = true;
    try {
      writeJsonFile(json_path_, json);
    } catch (const std::exception& e) {
      ROS_ERROR("avoid_driver: %s", e.what());
      written = false;
    }
    if (!prefix_.empty()) {
      std::ostringstream p, o;
      p << "x,y\n";
      for (const auto& w : path_.poses) p << w.pose.position.x << "," << w.pose.position.y << "\n";
      o << "x,y\n";
      for (const auto& c : cells) o << c.x() << "," << c.y() << "\n";
      try {
        writeFilesAtomically({{prefix_ + "_truth.csv", csv(truth_)}, {prefix_ + "_estimate.csv", csv(estimate_)},
                              {prefix_ + "_path.csv", p.str()}, {prefix_ + "_obstacle_cells.csv", o.str()}});
      } catch (const FileSaveError& e) {
        ROS_ERROR("avoid_driver: %s", e.what());
        written = false;
      }
    }
    ROS_INFO("avoid_driver: %s; goal error %.3f m, min clearance %.3f m, obstacle map error %.3f m", reached ? "reached" : "NOT reached",
             goal_err, min_clearance_, map_err);
    return written ? 0 : 1;
  }

  static std::string csv(const std::vector<std::array<double, 4>>& rows) {
    std::ostringstream f;
    f << "t,x,y,yaw\n";
    for (const auto& r : rows) f << r[0] << "," << r[1] << "," << r[2] << "," << r[3] << "\n";
    return f.str();
  }

  ros::NodeHandle nh_, pnh_;
  tf2_ros::Buffer buffer_;
  tf2_ros::TransformListener listener_;
  World world_;
  Eigen::Vector2d goal_, obstacle_;
  double goal_yaw_, obstacle_radius_, footprint_radius_, timeout_;
  std::string pose_frame_, base_frame_, json_path_, prefix_;
  std::mutex mutex_;
  std::vector<std::array<double, 4>> truth_, estimate_;
  double min_clearance_ = INFINITY;
  bool active_ = false, done_after_goal_ = false, failed_ = false;
  int replans_ = 0;
  std::vector<double> plan_ms_;
  nav_msgs::Path path_;
  nav_msgs::OccupancyGrid grid_;
  ros::Publisher goal_pub_;
  ros::Subscriber truth_sub_, state_sub_, status_sub_, path_sub_, grid_sub_;
};

}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  return wheelchair_nav::runDriverNode<wheelchair_nav::AvoidDriver>(argc, argv, "avoid_driver", 2);
}
