#pragma once
// Lockstep: after each camera frame the simulator waits (up to a timeout, wall time) until every
// followed topic has published a message stamped at or after that frame, so that an offline run
// processes every frame however slow its consumers are. Thread-safe: the followers' callbacks
// report() while the simulation thread waits.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace wheelchair_nav {

class LockstepGate {
 public:
  explicit LockstepGate(size_t followers) : last_stamps_(followers, -1.0) {}

  /// Follower `index` published a message stamped `stamp` (s).
  void report(size_t index, double stamp);
  /// Waits up to `timeout_s` until every follower for which `followed(index)` holds (e.g. it
  /// has a publisher) has reported a stamp at or after `t` (1 us tolerance). False on timeout.
  bool waitFor(double t, double timeout_s, const std::function<bool(size_t)>& followed);

 private:
  std::mutex mutex_;
  std::condition_variable caught_up_;
  std::vector<double> last_stamps_;
};

/// The stamp (s) of a serialized message whose definition starts with a Header: its first 12
/// bytes on the wire are seq, stamp.sec, stamp.nsec. Empty when it has no header.
std::optional<double> headerStamp(const std::string& message_definition, const std::vector<uint8_t>& serialized);

}  // namespace wheelchair_nav
