#pragma once
// The last N values of a measurement (processing times for diagnostics): count, percentiles.
#include <cstddef>
#include <deque>
#include <stdexcept>
#include <vector>

#include "wheelchair_nav/common/percentile.hpp"

namespace wheelchair_nav {

class RollingWindow {
 public:
  explicit RollingWindow(size_t capacity) : capacity_(capacity) {
    if (capacity_ == 0) throw std::invalid_argument("RollingWindow: capacity must be > 0");
  }
  void add(double value) {
    values_.push_back(value);
    if (values_.size() > capacity_) values_.pop_front();
  }
  void clear() { values_.clear(); }
  size_t size() const { return values_.size(); }
  /// Nearest-rank q-quantile of the values held; NaN when empty.
  double percentile(double q) const { return wheelchair_nav::percentile({values_.begin(), values_.end()}, q); }

 private:
  size_t capacity_;
  std::deque<double> values_;
};

}  // namespace wheelchair_nav
