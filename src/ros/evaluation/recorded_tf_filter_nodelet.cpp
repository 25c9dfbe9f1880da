// A recording's /tf for its replay, without the transforms the replay computes anew: the bag's
// odom -> base_link (encoder_odometry) and map -> odom (ekf_correction) would otherwise fight the
// replayed ones. Everything else (a driver's camera mounts, other joints) goes on to /tf as
// recorded, stamps unchanged. replay.launch plays the bag's /tf on `tf_in` (recorded/tf).
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <tf2_msgs/TFMessage.h>

#include <set>
#include <string>
#include <utility>

#include "wheelchair_nav/evaluation/recorded_tf_filter_config_reader.hpp"
#include "wheelchair_nav/ros/common/guarded_callback.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"

namespace wheelchair_nav {

class RecordedTfFilterNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    config_ = readConfigOrFail(getPrivateNodeHandle(), "recorded_tf_filter", &readRecordedTfFilterConfig<ParamReader>);
    dropped_pairs_ = {{config_.odom_frame, config_.base_frame}, {config_.map_frame, config_.odom_frame}};
    ros::NodeHandle& nh = getNodeHandle();
    tf_pub_ = nh.advertise<tf2_msgs::TFMessage>("/tf", 100);
    tf_sub_ = callbacks_.subscribe(nh, "tf_in", 100, &RecordedTfFilterNodelet::onTf, this);
    NODELET_INFO("recorded_tf_filter: %s -> /tf without %s -> %s and %s -> %s", tf_sub_.getTopic().c_str(),
                 config_.odom_frame.c_str(), config_.base_frame.c_str(), config_.map_frame.c_str(),
                 config_.odom_frame.c_str());
  }

  static std::string frameName(const std::string& f) { return !f.empty() && f[0] == '/' ? f.substr(1) : f; }

  void onTf(const tf2_msgs::TFMessage::ConstPtr& msg) {
    auto out = boost::make_shared<tf2_msgs::TFMessage>();
    for (const auto& t : msg->transforms)
      if (!dropped_pairs_.count({frameName(t.header.frame_id), frameName(t.child_frame_id)})) out->transforms.push_back(t);
    if (!out->transforms.empty()) tf_pub_.publish(out);
  }

  RecordedTfFilterConfig config_;
  CallbackGuard callbacks_{"recorded_tf_filter"};
  std::set<std::pair<std::string, std::string>> dropped_pairs_;  // (parent, child)
  ros::Publisher tf_pub_;
  ros::Subscriber tf_sub_;
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::RecordedTfFilterNodelet, nodelet::Nodelet)
