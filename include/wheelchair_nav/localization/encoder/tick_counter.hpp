#pragma once
// Differencing of hardware encoder counters that wrap around at 2^bits.
#include <cstdint>

namespace wheelchair_nav {

/// Signed tick change from `previous` to `current` of a counter `bits` wide (1..32), i.e.
/// the difference modulo 2^bits mapped into [-2^(bits-1), 2^(bits-1)). Correct across a
/// wrap-around as long as the true change is less than half the counter's range.
inline int64_t tickDelta(int64_t previous, int64_t current, int bits) {
  const uint64_t modulus = uint64_t{1} << bits;
  const uint64_t mask = modulus - 1;
  const uint64_t diff = (static_cast<uint64_t>(current) - static_cast<uint64_t>(previous)) & mask;
  const uint64_t half = modulus >> 1;
  return diff >= half ? static_cast<int64_t>(diff) - static_cast<int64_t>(modulus) : static_cast<int64_t>(diff);
}

/// A raw reading reduced to the counter's width, as the hardware would report it.
inline int64_t wrapTicks(int64_t ticks, int bits) {
  const uint64_t mask = (uint64_t{1} << bits) - 1;
  return static_cast<int64_t>(static_cast<uint64_t>(ticks) & mask);
}

}  // namespace wheelchair_nav
