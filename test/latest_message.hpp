#pragma once
// The last message a rostest node received on a topic: the AsyncSpinner's threads deliver while
// the test thread reads, so the message and the count of arrivals sit behind one mutex.
#include <ros/ros.h>

#include <mutex>
#include <string>

namespace wheelchair_nav {
namespace testing_utils {

template <typename Msg>
class LatestMessage {
 public:
  /// Subscribes at once; nothing has arrived yet (last() is a default message, count() 0).
  LatestMessage(ros::NodeHandle& nh, const std::string& topic, uint32_t queue_size = 10)
      : subscriber_(nh.subscribe<Msg>(topic, queue_size, [this](const typename Msg::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          last_ = *m;
          ++count_;
        })) {}
  // The subscription's callback holds `this`.
  LatestMessage(const LatestMessage&) = delete;
  LatestMessage& operator=(const LatestMessage&) = delete;

  /// A copy of the last message.
  Msg last() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_;
  }

  /// How many messages have arrived.
  int count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }

  bool received() const { return count() > 0; }

 private:
  mutable std::mutex mutex_;
  Msg last_;
  int count_ = 0;
  ros::Subscriber subscriber_;  // last: unsubscribes before the members above go
};

}  // namespace testing_utils
}  // namespace wheelchair_nav
