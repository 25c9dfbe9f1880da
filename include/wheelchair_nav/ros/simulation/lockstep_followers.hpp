#pragma once
// The topics the simulator's lockstep follows (any type with a Header), feeding a LockstepGate.
#include <ros/node_handle.h>
#include <ros/subscriber.h>
#include <topic_tools/shape_shifter.h>

#include <functional>
#include <string>
#include <vector>

#include "wheelchair_nav/ros/common/guarded_callback.hpp"
#include "wheelchair_nav/simulation/lockstep_gate.hpp"

namespace wheelchair_nav {

class LockstepFollowers {
 public:
  /// Called once per topic whose messages have no header (they cannot pace the simulation).
  using HeaderlessCallback = std::function<void(const std::string& topic, const std::string& datatype)>;

  LockstepFollowers(ros::NodeHandle& nh, const std::vector<std::string>& topics, HeaderlessCallback on_headerless);

  /// Waits up to `timeout_s` (wall) until every followed topic that has a publisher has
  /// published a message stamped at or after `t`; false on timeout.
  bool waitFor(double t, double timeout_s);

 private:
  void onMessage(size_t index, const topic_tools::ShapeShifter& msg);

  CallbackGuard callbacks_{"simulator lockstep"};
  LockstepGate gate_;
  std::vector<std::string> topics_;
  std::vector<ros::Subscriber> subs_;
  std::vector<bool> warned_;  // the callbacks' only
  HeaderlessCallback on_headerless_;
};

}  // namespace wheelchair_nav
