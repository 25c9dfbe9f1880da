// A map that grows (issue 13), through the whole ROS path: a move_base goal 18 m down a
// corridor, far beyond the obstacle map's start extent; the grid grows as the chair drives
// and the planner copes with its changing origin and size. Checks: SUCCEEDED, the chair at the
// goal by the truth and stopped, every true pose of the drive on the last grid, no contact
// with the world, and ~save_map's OctoMap loading back over the whole drive; ~save_map refuses
// bad prefixes with the reason (success false) and leaves the map saved before intact.
#include <actionlib/client/simple_action_client.h>
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <unistd.h>
#include <wheelchair_nav/SaveMap.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <mutex>
#include <vector>

#include "rostest_utils.hpp"
#include "wheelchair_nav/mapping/obstacle_mapper.hpp"
#include "wheelchair_nav/simulation/world.hpp"
#include "wheelchair_nav/simulation/world_footprints.hpp"

namespace wheelchair_nav {
namespace {

using Client = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;
using actionlib::SimpleClientGoalState;

class CorridorDrive : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::NodeHandle pnh("~");
    goal_ = {pnh.param("goal_x", 18.0), pnh.param("goal_y", 0.0)};
    footprint_radius_ = pnh.param("footprint_radius", 0.45);
    world_ = loadWorldYaml(pnh.param<std::string>("world_file", ""));
    truth_sub_ = nh_.subscribe<nav_msgs::Odometry>("ground_truth", 200, [this](const nav_msgs::Odometry::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      const Eigen::Vector2d mocap(m->pose.pose.position.x, m->pose.pose.position.y);
      // The start frame (odom: where the encoder odometry began) is the world's start pose.
      const double c = std::cos(world_.start_pose.z()), s = std::sin(world_.start_pose.z());
      const Eigen::Vector2d d = mocap - world_.start_pose.head<2>();
      truth_ = Eigen::Vector2d(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
      truth_stamp_ = m->header.stamp;
      if (recording_) drive_.push_back(truth_);
      min_clearance_ = std::min(min_clearance_, footprintClearance(world_, mocap) - footprint_radius_);
    });
    cmd_sub_ = nh_.subscribe<geometry_msgs::Twist>("cmd_vel", 50, [this](const geometry_msgs::Twist::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      last_cmd_ = *m;
    });
    grid_sub_ = nh_.subscribe<nav_msgs::OccupancyGrid>("obstacle_map/inflated", 2,
                                                       [this](const nav_msgs::OccupancyGrid::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (grid_ && (grid_->info.width != m->info.width || grid_->info.height != m->info.height ||
                    grid_->info.origin.position.x != m->info.origin.position.x ||
                    grid_->info.origin.position.y != m->info.origin.position.y))
        ++grid_changes_;
      grid_ = m;
    });
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);
    client_ = std::make_unique<Client>(nh_, "move_base", false);
    ASSERT_TRUE(client_->waitForServer(ros::Duration(30.0))) << "no move_base action server";
    ASSERT_TRUE(testing_utils::waitFor([this] {
      std::lock_guard<std::mutex> lock(mutex_);
      return !truth_stamp_.isZero() && grid_ && tf_buffer_.canTransform("odom", "base_link", ros::Time(0));
    }, 30.0)) << "no ground truth, obstacle map or odometry";
  }

  Eigen::Vector2d truth() {
    std::lock_guard<std::mutex> lock(mutex_);
    return truth_;
  }

  ros::NodeHandle nh_;
  std::mutex mutex_;
  World world_;
  Eigen::Vector2d goal_{18.0, 0.0};
  double footprint_radius_ = 0.45;
  Eigen::Vector2d truth_ = Eigen::Vector2d::Zero();
  ros::Time truth_stamp_;
  bool recording_ = false;
  std::vector<Eigen::Vector2d> drive_;
  double min_clearance_ = INFINITY;
  geometry_msgs::Twist last_cmd_;
  nav_msgs::OccupancyGrid::ConstPtr grid_;
  int grid_changes_ = 0;
  ros::Subscriber truth_sub_, cmd_sub_, grid_sub_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<Client> client_;
};

TEST_F(CorridorDrive, ReachesAGoalFarBeyondTheStartMapOnAGrowingGrid) {
  double start_width_m = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    start_width_m = grid_->info.width * grid_->info.resolution;
    ASSERT_LT(grid_->info.origin.position.x + start_width_m, goal_.x()) << "the goal must lie beyond the start map";
    recording_ = true;
    drive_.push_back(truth_);
  }
  const ros::Time t0 = ros::Time::now();
  const ros::WallTime wall0 = ros::WallTime::now();
  move_base_msgs::MoveBaseGoal goal;
  goal.target_pose.header.frame_id = "odom";
  goal.target_pose.header.stamp = ros::Time::now();
  goal.target_pose.pose.position.x = goal_.x();
  goal.target_pose.pose.position.y = goal_.y();
  goal.target_pose.pose.orientation.w = 1.0;
  client_->sendGoal(goal);
  // Sim seconds: the rotate-then-translate controller needs about 150 for the 18 m.
  ASSERT_TRUE(client_->waitForResult(ros::Duration(300.0))) << "no result; the chair is at " << truth().transpose();
  const double drive_s = (ros::Time::now() - t0).toSec();
  const double wall_s = (ros::WallTime::now() - wall0).toSec();
  const SimpleClientGoalState state = client_->getState();
  EXPECT_EQ(state, SimpleClientGoalState::SUCCEEDED) << state.toString() << ": " << state.getText();

  // Stopped: a second later the truth moved < 5 mm and the last command is a stop.
  testing_utils::waitFor([] { return false; }, 0.3);
  const Eigen::Vector2d before = truth();
  testing_utils::waitFor([] { return false; }, 1.0);
  const Eigen::Vector2d after = truth();
  EXPECT_LT((after - before).norm(), 0.005) << "the chair still moves";
  const double goal_tolerance = ros::NodeHandle("path_planner").param("goal_tolerance", 0.0);
  ASSERT_GT(goal_tolerance, 0.0) << "the planner's goal_tolerance parameter is not set";
  const double final_error = (after - goal_).norm();
  EXPECT_LT(final_error, goal_tolerance);
  // The ideal platform's odometry is the truth here: the grid's odom frame is the truth's frame.
  const auto odom = tf_buffer_.lookupTransform("odom", "base_link", ros::Time(0)).transform.translation;
  EXPECT_LT((Eigen::Vector2d(odom.x, odom.y) - after).norm(), 0.05) << "odom is not the start frame";

  std::lock_guard<std::mutex> lock(mutex_);
  recording_ = false;
  EXPECT_EQ(last_cmd_.linear.x, 0.0);
  EXPECT_EQ(last_cmd_.angular.z, 0.0);
  double driven = 0.0;
  for (size_t i = 1; i < drive_.size(); ++i) driven += (drive_[i] - drive_[i - 1]).norm();
  EXPECT_GT(driven, 0.98 * (goal_ - drive_.front()).norm());
  EXPECT_GT(min_clearance_, 0.0) << "the chair's footprint touched the world";

  // The whole drive lies on the last grid, which grew beyond its start extent.
  const auto& info = grid_->info;
  const Eigen::Vector2d lo(info.origin.position.x, info.origin.position.y);
  const Eigen::Vector2d hi = lo + info.resolution * Eigen::Vector2d(info.width, info.height);
  EXPECT_GT(info.width * info.resolution, start_width_m);
  EXPECT_GE(grid_changes_, 1);
  size_t outside = 0;
  for (const Eigen::Vector2d& p : drive_) outside += (p.array() < lo.array()).any() || (p.array() >= hi.array()).any();
  EXPECT_EQ(outside, 0u) << "of " << drive_.size() << " true poses, on a grid over [" << lo.transpose() << "] - ["
                         << hi.transpose() << "]";
  ROS_INFO("corridor_drive: %s after %.1f s sim (%.1f s wall), %.2f m driven, final error %.3f m, min clearance "
           "%.3f m, grid %ux%u at (%.2f, %.2f) after %d changes of extent", state.toString().c_str(), drive_s, wall_s,
           driven, final_error, min_clearance_, info.width, info.height, lo.x(), lo.y(), grid_changes_);
  RecordProperty("driven_m", std::to_string(driven));
  RecordProperty("drive_sim_s", std::to_string(drive_s));
  RecordProperty("drive_wall_s", std::to_string(wall_s));
  RecordProperty("final_error_m", std::to_string(final_error));

  // ~save_map with a file name; the saved OctoMap loads back and its known space spans the drive.
  const std::string prefix = "/tmp/wheelchair_nav_corridor_drive_" + std::to_string(getpid());
  SaveMap save;
  save.request.prefix = prefix;
  ASSERT_TRUE(ros::service::call("obstacle_mapper/save_map", save)) << "no obstacle_mapper/save_map";
  EXPECT_TRUE(save.response.success) << save.response.message;
  ObstacleMapperConfig config;
  config.resolution = ros::NodeHandle("obstacle_mapper").param("resolution", 0.0);  // not the grid's float
  ObstacleMapper loaded(config);
  ASSERT_EQ(loaded.load(prefix + ".bt"), "");
  const Eigen::AlignedBox3f known = loaded.knownBounds();
  EXPECT_GT(known.max().x(), goal_.x());
  EXPECT_LT(known.min().x(), 1.0f);  // the first views, from the start
  for (const char* ext : {".bt", ".yaml", ".pgm"}) {
    std::FILE* f = std::fopen((prefix + ext).c_str(), "rb");
    EXPECT_NE(f, nullptr) << prefix << ext << " was not written";
    if (f) std::fclose(f);
    std::remove((prefix + ext).c_str());
  }
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A prefix that names a directory, lies under a missing or a non-directory parent, or holds a
// NUL or a control character is refused with the reason; the map saved before stays intact.
TEST_F(CorridorDrive, SaveMapRefusesBadPrefixesAndKeepsTheSavedMap) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("wheelchair_nav_save_map_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "maps");
  std::ofstream(dir / "plain_file") << "x";
  const std::string good = (dir / "map").string();
  SaveMap save;
  save.request.prefix = good;
  ASSERT_TRUE(ros::service::call("obstacle_mapper/save_map", save)) << "no obstacle_mapper/save_map";
  ASSERT_TRUE(save.response.success) << save.response.message;
  const std::string bt = fileBytes(good + ".bt"), yaml = fileBytes(good + ".yaml"), pgm = fileBytes(good + ".pgm");
  ASSERT_FALSE(bt.empty() || yaml.empty() || pgm.empty());

  const std::vector<std::pair<std::string, std::string>> refused = {
      {(dir / "maps").string(), "is a directory"},
      {(dir / "maps").string() + "/", "directory"},
      {(dir / "missing" / "map").string(), "No such file or directory"},
      {(dir / "plain_file" / "map").string(), "Not a directory"},
      {good + std::string(1, '\0') + "x", "NUL"},
      {good + "\n", "control character"},
  };
  for (const auto& [prefix, reason] : refused) {
    SaveMap bad;
    bad.request.prefix = prefix;
    ASSERT_TRUE(ros::service::call("obstacle_mapper/save_map", bad)) << "no obstacle_mapper/save_map";
    EXPECT_FALSE(bad.response.success) << "saved under a bad prefix: " << bad.response.message;
    EXPECT_NE(bad.response.message.find(reason), std::string::npos)
        << "the reason '" << reason << "' is missing from: " << bad.response.message;
  }
  EXPECT_EQ(fileBytes(good + ".bt"), bt);
  EXPECT_EQ(fileBytes(good + ".yaml"), yaml);
  EXPECT_EQ(fileBytes(good + ".pgm"), pgm);
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"map.bt", "map.pgm", "map.yaml", "maps", "plain_file"}));
  EXPECT_TRUE(fs::is_empty(dir / "maps"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  return wheelchair_nav::testing_utils::runRosTests(argc, argv, "corridor_drive_test", 2);
}
