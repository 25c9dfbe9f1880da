#pragma once
// A function run later from a callback queue, as one of its callbacks: what a callback made
// under someone else's lock (actionlib's goal and preempt callbacks) hands on, so that the
// work runs after that lock is released.
#include <ros/callback_queue_interface.h>

#include <boost/make_shared.hpp>
#include <cstdint>
#include <functional>
#include <utility>

namespace wheelchair_nav {

class DeferredCall : public ros::CallbackInterface {
 public:
  explicit DeferredCall(std::function<void()> f) : f_(std::move(f)) {}
  CallResult call() override {
    f_();
    return Success;
  }

 private:
  std::function<void()> f_;
};

/// Queues `f` on `queue`; `owner` lets the owner remove what is still queued (removeByID).
inline void callLater(ros::CallbackQueueInterface& queue, uint64_t owner, std::function<void()> f) {
  queue.addCallback(boost::make_shared<DeferredCall>(std::move(f)), owner);
}

}  // namespace wheelchair_nav
