#pragma once
// A nodelet's one tf2 buffer and the listener that fills it.
#include <ros/node_handle.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

namespace wheelchair_nav {

/// Made together in onInit (std::make_unique<TfListening>(getNodeHandle())), so that the
/// listener never outlives the buffer it writes into: it is declared after it, so destroyed first.
struct TfListening {
  explicit TfListening(ros::NodeHandle& nh) : listener(buffer, nh) {}
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener;
};

}  // namespace wheelchair_nav
