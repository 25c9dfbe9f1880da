#pragma once
// Which encoder readings reach the odometry when their stamps go back. A reading older than
// the last one by at most max_reorder is out of order (the odometry ignores it). One older
// still is either a lone late reading (a driver's hiccup: drop it, the odometry goes on) or
// the start of a new timeline (a looping bag: the odometry must start over). One reading
// cannot tell them apart, so a jump back is held until kConfirmations readings in a row go on
// from it; then they all go to the odometry (the first resets it). A reading in order again
// before that drops the held ones: one late reading never resets the odometry to the origin.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace wheelchair_nav {

struct GatedEncoderReading {
  double t = 0.0;        ///< s: its stamp
  int64_t stamp_ns = 0;  ///< the same stamp exactly, for the outputs
  int64_t left = 0, right = 0;
  uint32_t ticks_per_revolution = 0;
};

class TimeJumpGate {
 public:
  static constexpr size_t kConfirmations = 3;
  /// `max_reorder_s`: the odometry's (EncoderOdometryConfig::max_reorder_s).
  explicit TimeJumpGate(double max_reorder_s) : max_reorder_s_(max_reorder_s) {}

  /// The readings to integrate now, in order, given the odometry's last stamp (`last_t`,
  /// ignored before any reading passed): `r` alone; none while a jump back is held; or the
  /// held readings once a jump back is confirmed.
  std::vector<GatedEncoderReading> admit(const GatedEncoderReading& r, double last_t);
  /// Readings of an unconfirmed jump back, dropped, since the start.
  size_t dropped() const { return dropped_; }
  bool holding() const { return !held_.empty(); }

 private:
  double max_reorder_s_;
  bool passed_any_ = false;
  std::vector<GatedEncoderReading> held_;
  size_t dropped_ = 0;
};

}  // namespace wheelchair_nav
