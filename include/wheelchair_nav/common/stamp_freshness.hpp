#pragma once
// The one freshness rule for every stamped input the chair acts on (poses, clouds, paths,
// commands): older than its timeout, or newer than a small tolerance (a clock that disagrees,
// a reading stamped ahead), is stale. A stamp from the future must never count as fresh: it
// would stay "the newest" for as long as it is ahead.
#include <cmath>
#include <string>

namespace wheelchair_nav {

struct StampFreshness {
  double timeout = 0.5;           ///< s: older is stale
  /// s: newer than now + this is stale. 0.2 s: under sim time or a bag, /clock reaches each
  /// process late when the CPU is loaded (the suite saw readings and clouds 0.05-0.08 s "ahead"
  /// at half real time); the rule is for a clock that disagrees by seconds.
  double future_tolerance = 0.2;
  /// Empty when valid, else "name: why".
  std::string validate() const {
    if (!(timeout > 0.0) || !std::isfinite(timeout)) return "timeout: must be finite and > 0";
    if (!(future_tolerance >= 0.0) || !std::isfinite(future_tolerance))
      return "future_tolerance: must be finite and >= 0";
    return "";
  }
};

enum class StampAge { kFresh, kOld, kFuture };

/// How `stamp` (s) reads at `now` (s) under `rule`; a non-finite stamp or clock is kOld.
inline StampAge stampAge(double now, double stamp, const StampFreshness& rule) {
  const double age = now - stamp;
  if (!std::isfinite(age)) return StampAge::kOld;
  if (age > rule.timeout) return StampAge::kOld;
  if (-age > rule.future_tolerance) return StampAge::kFuture;
  return StampAge::kFresh;
}

/// Whether `stamp` is more than `tolerance` s ahead of `now` (a non-finite one counts as ahead).
inline bool stampedAhead(double now, double stamp, double tolerance) {
  return !(stamp - now <= tolerance);
}

inline bool isFresh(double now, double stamp, const StampFreshness& rule) {
  return stampAge(now, stamp, rule) == StampAge::kFresh;
}

}  // namespace wheelchair_nav
