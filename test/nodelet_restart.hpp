#pragma once
// Unloads and loads a nodelet through its manager's services, as a crash and a respawn would
// (the parameters stay on the server; the launch's loader process exits with its bond).
#include <nodelet/NodeletLoad.h>
#include <nodelet/NodeletUnload.h>
#include <ros/ros.h>

#include <string>

namespace wheelchair_nav {
namespace testing_utils {

inline bool unloadNodelet(const std::string& manager, const std::string& name) {
  nodelet::NodeletUnload srv;
  srv.request.name = name;
  return ros::service::waitForService(manager + "/unload_nodelet", ros::Duration(10.0)) &&
         ros::service::call(manager + "/unload_nodelet", srv) && srv.response.success;
}

/// Loaded with no remapping and no bond (the manager keeps it until it is unloaded).
inline bool loadNodelet(const std::string& manager, const std::string& name, const std::string& type) {
  nodelet::NodeletLoad srv;
  srv.request.name = name;
  srv.request.type = type;
  return ros::service::waitForService(manager + "/load_nodelet", ros::Duration(10.0)) &&
         ros::service::call(manager + "/load_nodelet", srv) && srv.response.success;
}

}  // namespace testing_utils
}  // namespace wheelchair_nav
