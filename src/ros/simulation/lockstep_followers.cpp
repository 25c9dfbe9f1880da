#include "wheelchair_nav/ros/simulation/lockstep_followers.hpp"

#include <cstdint>

namespace wheelchair_nav {

LockstepFollowers::LockstepFollowers(ros::NodeHandle& nh, const std::vector<std::string>& topics,
                                     HeaderlessCallback on_headerless)
    : gate_(topics.size()), topics_(topics), warned_(topics.size(), false), on_headerless_(std::move(on_headerless)) {
  for (size_t i = 0; i < topics_.size(); ++i)
    subs_.push_back(nh.subscribe<topic_tools::ShapeShifter>(
        topics_[i], 10, callbacks_.wrap(topics_[i], [this, i](const topic_tools::ShapeShifter::ConstPtr& m) { onMessage(i, *m); })));
}

void LockstepFollowers::onMessage(size_t index, const topic_tools::ShapeShifter& msg) {
  std::vector<uint8_t> buffer(msg.size());
  ros::serialization::OStream stream(buffer.data(), buffer.size());
  msg.write(stream);
  const std::optional<double> stamp = headerStamp(msg.getMessageDefinition(), buffer);
  if (!stamp) {
    if (!warned_[index]) on_headerless_(topics_[index], msg.getDataType());
    warned_[index] = true;
    return;
  }
  gate_.report(index, *stamp);
}

bool LockstepFollowers::waitFor(double t, double timeout_s) {
  return gate_.waitFor(t, timeout_s, [this](size_t i) { return subs_[i].getNumPublishers() > 0; });
}

}  // namespace wheelchair_nav
