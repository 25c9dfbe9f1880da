#include "wheelchair_nav/simulation/lockstep_gate.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <sstream>

namespace wheelchair_nav {

void LockstepGate::report(size_t index, double stamp) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_stamps_.at(index) = std::max(last_stamps_.at(index), stamp);
  }
  caught_up_.notify_all();
}

bool LockstepGate::waitFor(double t, double timeout_s, const std::function<bool(size_t)>& followed) {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto caught_up = [&] {
    for (size_t i = 0; i < last_stamps_.size(); ++i)
      if (followed(i) && last_stamps_[i] < t - 1e-6) return false;
    return true;
  };
  return caught_up_.wait_for(lock, std::chrono::duration<double>(timeout_s), caught_up);
}

std::optional<double> headerStamp(const std::string& message_definition, const std::vector<uint8_t>& serialized) {
  std::istringstream definition(message_definition);
  std::string line;
  while (std::getline(definition, line) && (line.empty() || line[0] == '#')) {
  }
  if (line.rfind("Header header", 0) != 0 || serialized.size() < 12) return std::nullopt;
  uint32_t sec = 0, nsec = 0;
  std::memcpy(&sec, serialized.data() + 4, 4);
  std::memcpy(&nsec, serialized.data() + 8, 4);
  return sec + 1e-9 * nsec;
}

}  // namespace wheelchair_nav
