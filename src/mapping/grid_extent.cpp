#include "wheelchair_nav/mapping/grid_extent.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace wheelchair_nav {

namespace {

/// Keeps values a rounding error off a multiple from snapping a whole chunk further.
constexpr double kSnap = 1e-9;

GridExtentConfig validated(GridExtentConfig config) {
  const std::string why = config.validate();
  if (!why.empty()) throw std::invalid_argument("GridExtentConfig: " + why);
  return config;
}

double roundUpTo(double value, double step) { return std::ceil(value / step - kSnap) * step; }

}  // namespace

bool parseGridMode(const std::string& name, GridMode* mode) {
  if (name == "bounds") *mode = GridMode::kBounds;
  else if (name == "rolling") *mode = GridMode::kRolling;
  else return false;
  return true;
}

const char* toString(GridMode mode) { return mode == GridMode::kRolling ? "rolling" : "bounds"; }

std::string GridExtentConfig::validate() const {
  std::ostringstream why;
  const double chunk_cells = chunk / resolution;
  const double two_chunks_cells = 4.0 * chunk_cells * chunk_cells;
  if (!(resolution > 0.0 && std::isfinite(resolution))) why << "resolution: must be > 0, got " << resolution;
  else if (!(std::isfinite(chunk) && chunk >= resolution && std::abs(chunk_cells - std::round(chunk_cells)) < 1e-6))
    why << "grid_chunk: must be a finite multiple of the resolution (" << resolution << " m), got " << chunk;
  else if (!(std::isfinite(rolling_window_size) && rolling_window_size >= 2.0 * chunk))
    why << "rolling_window_size: must be >= 2 grid chunks (" << 2.0 * chunk << " m), got " << rolling_window_size;
  else if (max_cells > std::numeric_limits<int>::max())
    why << "max_grid_cells: must be <= " << std::numeric_limits<int>::max() << ", got " << max_cells;
  else if (static_cast<double>(max_cells) < two_chunks_cells)
    why << "max_grid_cells: must allow a square of 2 x 2 grid chunks (" << two_chunks_cells << " cells), got " << max_cells;
  else if (mode == GridMode::kRolling) {
    const double side_cells = std::round(roundUpTo(rolling_window_size, chunk) / resolution);
    if (side_cells * side_cells > static_cast<double>(max_cells))
      why << "rolling_window_size: " << rolling_window_size << " m (in chunks of " << chunk << " m) needs "
          << side_cells * side_cells << " cells, more than max_grid_cells " << max_cells;
  }
  return why.str();
}

GridExtentPolicy::GridExtentPolicy(GridExtentConfig config) : config_(validated(config)) {}

long long GridExtentPolicy::cellsOf(const Eigen::AlignedBox2d& extent) const {
  if (extent.isEmpty()) return 0;
  const Eigen::Vector2d cells = (extent.sizes() / config_.resolution).array().round();
  return static_cast<long long>(cells.x()) * static_cast<long long>(cells.y());
}

double GridExtentPolicy::cappedSide() const {
  const double side = std::sqrt(static_cast<double>(config_.max_cells)) * config_.resolution;
  return std::floor(side / config_.chunk + kSnap) * config_.chunk;
}

Eigen::AlignedBox2d GridExtentPolicy::windowAround(const Eigen::Vector2d& centre, double side) const {
  const double chunk = config_.chunk;
  const Eigen::Vector2d lo = ((centre.array() - 0.5 * side) / chunk).round() * chunk;
  return Eigen::AlignedBox2d(lo, lo + Eigen::Vector2d::Constant(side));
}

Eigen::AlignedBox2d GridExtentPolicy::next(const Eigen::AlignedBox2d& current, const Eigen::AlignedBox2d& known,
                                           const Eigen::Vector2d& sensor, bool* capped) const {
  if (capped) *capped = false;
  if (!sensor.allFinite()) return current;
  if (config_.mode == GridMode::kRolling) return windowAround(sensor, roundUpTo(config_.rolling_window_size, config_.chunk));
  if (!current.isEmpty() && (known.isEmpty() || current.contains(known))) return current;
  Eigen::AlignedBox2d want = known.isEmpty() ? Eigen::AlignedBox2d(sensor, sensor) : known;
  want.min().array() -= 0.5 * config_.chunk;
  want.max().array() += 0.5 * config_.chunk;
  if (!current.isEmpty()) want.extend(current);
  const double chunk = config_.chunk;
  want.min() = ((want.min().array() / chunk + kSnap).floor() * chunk).matrix();
  want.max() = ((want.max().array() / chunk - kSnap).ceil() * chunk).matrix();
  if (cellsOf(want) <= config_.max_cells) return want;
  if (capped) *capped = true;
  return windowAround(sensor, cappedSide());
}

}  // namespace wheelchair_nav
