#pragma once
// The benchmarks' and tools' percentile: nearest rank, so a reported p95 is a measured value.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace wheelchair_nav {

/// q-quantile (0 < q <= 1) by nearest rank; NaN for no values.
inline double percentile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const size_t rank = static_cast<size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::min(values.size(), std::max<size_t>(rank, 1)) - 1];
}

}  // namespace wheelchair_nav
