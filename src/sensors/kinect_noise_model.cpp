#include "wheelchair_nav/sensors/kinect_noise_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace wheelchair_nav {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kNormalTableBits = 16;
constexpr size_t kNormalTableSize = size_t{1} << kNormalTableBits;

double standardNormalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

/// Quantiles of N(0,1) at probabilities (i + 0.5) / size: drawing a uniform index gives a
/// normal variate with no per-pixel transcendental function. Rescaled to unit variance
/// (the table's tails stop at about 4.3 sigma).
std::vector<float> makeStandardNormalTable() {
  std::vector<double> quantile(kNormalTableSize);
  const size_t half = kNormalTableSize / 2;
  double x = -4.5;  // left of the first quantile: Newton then climbs monotonically
  for (size_t i = 0; i < half; ++i) {
    const double p = (static_cast<double>(i) + 0.5) / kNormalTableSize;
    for (int iteration = 0; iteration < 50; ++iteration) {
      const double density = std::exp(-0.5 * x * x) / std::sqrt(2.0 * kPi);
      const double step = (standardNormalCdf(x) - p) / density;
      x -= step;
      if (std::abs(step) < 1e-12) break;
    }
    quantile[i] = x;
    quantile[kNormalTableSize - 1 - i] = -x;  // exact symmetry: zero mean
  }
  double sum_sq = 0.0;
  for (double q : quantile) sum_sq += q * q;
  const double scale = 1.0 / std::sqrt(sum_sq / kNormalTableSize);
  std::vector<float> table(kNormalTableSize);
  for (size_t i = 0; i < kNormalTableSize; ++i) table[i] = static_cast<float>(quantile[i] * scale);
  return table;
}

/// Depth [m] to the driver's millimetres, saturating at the 16-bit maximum.
uint16_t millimetres(double z) { return static_cast<uint16_t>(std::min(std::max(z, 0.0) * 1000.0 + 0.5, 65535.0)); }

/// splitmix64: tiny state, passes BigCrush, any seed (0 included) is fine.
inline uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// One image row and its vertical neighbours (the row itself at the image border).
struct RowView {
  const float* depth;
  const float* up;
  const float* down;
  const float* cosine;
};

/// Range gate, grazing gate and edge holes. passes4 does four pixels at once with SSE2
/// (part of every x86_64) and gives exactly the same answers as passes, the same IEEE
/// operations in the same order.
struct PixelGate {
  explicit PixelGate(const KinectNoiseParams& p)
      : min_range(static_cast<float>(p.min_range)),
        max_range(static_cast<float>(p.max_range)),
        min_cos(static_cast<float>(p.min_cos_incidence)),
        jump_abs(static_cast<float>(p.edge_jump_m)),
        jump_rel(static_cast<float>(p.edge_jump_relative)) {}

  bool isEdge(float z, float neighbour) const {
    return std::abs(z - neighbour) > std::max(jump_abs, jump_rel * std::min(z, neighbour));
  }

  bool passes(float z, float cosine, float left, float right, float up, float down) const {
    if (!(z >= min_range && z <= max_range && cosine >= min_cos)) return false;
    return !(isEdge(z, left) || isEdge(z, right) || isEdge(z, up) || isEdge(z, down));
  }

  /// Bit k set: pixel u + k passes. Needs 1 <= u and u + 4 < width.
  int passes4(const RowView& row, int u) const {
#if defined(__SSE2__)
    const __m128 z = _mm_loadu_ps(row.depth + u);
    const __m128 abs_mask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
    const __m128 abs_jump = _mm_set1_ps(jump_abs), rel_jump = _mm_set1_ps(jump_rel);
    auto edge = [&](__m128 n) {
      const __m128 threshold = _mm_max_ps(abs_jump, _mm_mul_ps(rel_jump, _mm_min_ps(z, n)));
      return _mm_cmpgt_ps(_mm_and_ps(_mm_sub_ps(z, n), abs_mask), threshold);
    };
    const __m128 in_range = _mm_and_ps(_mm_cmpge_ps(z, _mm_set1_ps(min_range)), _mm_cmple_ps(z, _mm_set1_ps(max_range)));
    const __m128 facing = _mm_cmpge_ps(_mm_loadu_ps(row.cosine + u), _mm_set1_ps(min_cos));
    const __m128 edges = _mm_or_ps(_mm_or_ps(edge(_mm_loadu_ps(row.depth + u - 1)), edge(_mm_loadu_ps(row.depth + u + 1))),
                                   _mm_or_ps(edge(_mm_loadu_ps(row.up + u)), edge(_mm_loadu_ps(row.down + u))));
    return _mm_movemask_ps(_mm_andnot_ps(edges, _mm_and_ps(in_range, facing)));
#else
    int mask = 0;
    for (int k = 0; k < 4; ++k) {
      const int i = u + k;
      if (passes(row.depth[i], row.cosine[i], row.depth[i - 1], row.depth[i + 1], row.up[i], row.down[i]))
        mask |= 1 << k;
    }
    return mask;
#endif
  }

  float min_range, max_range, min_cos, jump_abs, jump_rel;
};

}  // namespace

KinectNoiseModel::KinectNoiseModel(KinectNoiseParams params, uint64_t seed)
    : params_(params), rng_state_(seed), standard_normal_(makeStandardNormalTable()) {
  const KinectNoiseParams& p = params_;
  if (!(p.min_range > 0.0 && p.max_range > p.min_range))
    throw std::invalid_argument("KinectNoiseParams: need 0 < min_range < max_range");
  if (!(p.focal_px > 0.0 && p.baseline_m > 0.0 && p.disparity_subpixel > 0.0))
    throw std::invalid_argument("KinectNoiseParams: focal_px, baseline_m and disparity_subpixel must be > 0");
  if (!(p.axial_sigma_coeff >= 0.0 && p.edge_jump_m >= 0.0 && p.edge_jump_relative >= 0.0))
    throw std::invalid_argument("KinectNoiseParams: axial_sigma_coeff and edge jumps must be >= 0");
  if (!(p.random_dropout >= 0.0 && p.random_dropout <= 1.0))
    throw std::invalid_argument("KinectNoiseParams: random_dropout must be in [0, 1]");
  if (!(p.min_cos_incidence >= 0.0 && p.min_cos_incidence <= 1.0))
    throw std::invalid_argument("KinectNoiseParams: min_cos_incidence must be in [0, 1]");

  // Level k (disparity k * subpixel) measures depth L / k. Levels past the table (depths
  // below half the minimum range, reachable only with absurd noise) are computed directly.
  const double levels_times_z = p.focal_px * p.baseline_m / p.disparity_subpixel;
  const size_t level_count = static_cast<size_t>(std::ceil(levels_times_z / (0.5 * p.min_range))) + 2;
  millimetres_of_level_.resize(level_count);
  millimetres_of_level_[0] = 0;  // zero disparity: infinitely far, no return
  for (size_t k = 1; k < level_count; ++k) millimetres_of_level_[k] = millimetres(levels_times_z / k);
}

void KinectNoiseModel::apply(const DepthFrame& ideal, std::vector<uint16_t>& depth_mm) {
  const int width = ideal.width, height = ideal.height;
  const size_t pixels = static_cast<size_t>(std::max(width, 0)) * static_cast<size_t>(std::max(height, 0));
  if (width < 0 || height < 0 || ideal.depth.size() != pixels || ideal.cos_incidence.size() != pixels)
    throw std::invalid_argument("KinectNoiseModel::apply: frame buffers do not match width * height");
  depth_mm.resize(pixels);

  const PixelGate gate(params_);
  const float sigma_coeff = static_cast<float>(params_.axial_sigma_coeff);
  // Disparity in units of quantisation steps: level = (f b / subpixel) / z.
  const float levels_times_z = static_cast<float>(params_.focal_px * params_.baseline_m / params_.disparity_subpixel);
  // Dropout compares the low 32 random bits against p * 2^32.
  const uint64_t dropout_threshold = static_cast<uint64_t>(std::ldexp(params_.random_dropout, 32));
  const float* normal = standard_normal_.data();
  const uint16_t* millimetres_of_level = millimetres_of_level_.data();
  const int level_count = static_cast<int>(millimetres_of_level_.size());

  // A local copy of the state lets the compiler keep it in a register.
  uint64_t rng_state = rng_state_;
  // Dropout, axial noise, disparity quantisation and millimetres for a pixel that passed the gates.
  auto measure = [&](float z) -> uint16_t {
    const uint64_t random = splitmix64(rng_state);
    if ((random & 0xFFFFFFFFull) < dropout_threshold) return 0;
    const float noisy = z + sigma_coeff * z * z * normal[random >> (64 - kNormalTableBits)];
    if (!(noisy > 0.0f)) return 0;
    // Positive, so truncation after +0.5 rounds (and avoids a libm call without SSE4.1).
    const int level = static_cast<int>(std::min(levels_times_z / noisy, 1e9f) + 0.5f);
    return level < level_count ? millimetres_of_level[level] : millimetres(levels_times_z / level);
  };

  for (int v = 0; v < height; ++v) {
    const size_t row_start = static_cast<size_t>(v) * width;
    RowView view;
    view.depth = ideal.depth.data() + row_start;
    // Outside the image a pixel's own row stands in: no jump there.
    view.up = v > 0 ? view.depth - width : view.depth;
    view.down = v + 1 < height ? view.depth + width : view.depth;
    view.cosine = ideal.cos_incidence.data() + row_start;
    uint16_t* out = depth_mm.data() + row_start;

    auto single = [&](int u) {
      const float z = view.depth[u];
      const float left = u > 0 ? view.depth[u - 1] : z;
      const float right = u + 1 < width ? view.depth[u + 1] : z;
      out[u] = gate.passes(z, view.cosine[u], left, right, view.up[u], view.down[u]) ? measure(z) : 0;
    };
    if (width > 0) single(0);
    int u = 1;
    // Groups of four with both horizontal neighbours inside the image.
    for (; u + 4 < width; u += 4) {
      int mask = gate.passes4(view, u);
      for (int k = 0; k < 4; ++k) out[u + k] = 0;
      while (mask != 0) {
        const int k = __builtin_ctz(static_cast<unsigned>(mask));
        mask &= mask - 1;
        out[u + k] = measure(view.depth[u + k]);
      }
    }
    for (; u < width; ++u) single(u);
  }
  rng_state_ = rng_state;
}

}  // namespace wheelchair_nav
