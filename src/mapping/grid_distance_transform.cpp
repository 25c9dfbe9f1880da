#include "wheelchair_nav/mapping/grid_distance_transform.hpp"

#include <algorithm>
#include <limits>

namespace wheelchair_nav {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// One 1-D pass: out[q] = min_p (q - p)^2 + f[p] over n samples. v, z are scratch (n and n + 1).
void distanceTransform1d(const double* f, int n, double* out, std::vector<int>& v, std::vector<double>& z) {
  int k = -1;  // index of the rightmost parabola in the lower envelope
  for (int q = 0; q < n; ++q) {
    if (f[q] == kInfinity) continue;  // no parabola from an obstacle-free sample
    double s = -kInfinity;
    while (k >= 0) {
      const int p = v[k];
      s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -kInfinity : s;
    z[k + 1] = kInfinity;
  }
  if (k < 0) {
    for (int q = 0; q < n; ++q) out[q] = kInfinity;
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double d = q - v[j];
    out[q] = d * d + f[v[j]];
  }
}

}  // namespace

std::vector<double> squaredCellDistanceToObstacles(const Grid2D& grid, int occupied_threshold) {
  const int w = grid.width, h = grid.height;
  std::vector<double> result(grid.size(), kInfinity);
  for (size_t i = 0; i < grid.size(); ++i)
    if (grid.cells[i] >= occupied_threshold) result[i] = 0.0;

  const int n = std::max(w, h);
  std::vector<double> in(n), out(n), z(n + 1);
  std::vector<int> v(n);
  // Columns first (stride w), then rows on the columns' result.
  for (int x = 0; x < w; ++x) {
    for (int y = 0; y < h; ++y) in[y] = result[static_cast<size_t>(y) * w + x];
    distanceTransform1d(in.data(), h, out.data(), v, z);
    for (int y = 0; y < h; ++y) result[static_cast<size_t>(y) * w + x] = out[y];
  }
  for (int y = 0; y < h; ++y) {
    double* row = result.data() + static_cast<size_t>(y) * w;
    std::copy(row, row + w, in.begin());
    distanceTransform1d(in.data(), w, row, v, z);
  }
  return result;
}

}  // namespace wheelchair_nav
