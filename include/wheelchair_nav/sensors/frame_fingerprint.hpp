#pragma once
// A cheap fingerprint of a sensor frame's bytes (FNV-1a over every 61st 8-byte word and the
// size): equal fingerprints of consecutive frames mean a frozen camera, since real depth frames
// always differ by their noise. Costs ~0.1 ms for a 640 x 480 cloud instead of ~5 ms for all bytes.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace wheelchair_nav {

inline uint64_t frameFingerprint(const void* data, size_t size) {
  uint64_t h = 1469598103934665603ull;
  const auto mix = [&h](uint64_t word) {
    for (int i = 0; i < 8; ++i) {
      h ^= (word >> (8 * i)) & 0xffu;
      h *= 1099511628211ull;
    }
  };
  mix(size);
  const uint8_t* bytes = static_cast<const uint8_t*>(data);
  for (size_t offset = 0; offset + 8 <= size; offset += 8 * 61) {
    uint64_t word;
    std::memcpy(&word, bytes + offset, 8);
    mix(word);
  }
  return h;
}

inline uint64_t frameFingerprint(const std::vector<uint8_t>& data) { return frameFingerprint(data.data(), data.size()); }

}  // namespace wheelchair_nav
