#pragma once
// Where the mapper's 2-D grid lies: it follows the OctoMap's known area (grown in chunks, so
// that its origin and size change rarely and without limit but a memory cap), or rolls with
// the chair as a fixed-size window. Pure geometry: the projector fills the cells.
#include <Eigen/Geometry>
#include <string>

namespace wheelchair_nav {

enum class GridMode {
  kBounds,   ///< the grid covers everything mapped so far (and its start extent)
  kRolling,  ///< a square window around the sensor; cells that fall out are dropped
};

/// "bounds" / "rolling" -> mode; false for anything else.
bool parseGridMode(const std::string& name, GridMode* mode);
const char* toString(GridMode mode);

struct GridExtentConfig {
  GridMode mode = GridMode::kBounds;
  double resolution = 0.05;  ///< m per cell (the grid's)
  /// m: extents snap outwards to multiples of this, and a growing grid gains at least half of
  /// it beyond what made it grow, so it is re-made once per few metres driven, not per cloud.
  double chunk = 4.0;
  double rolling_window_size = 16.0;  ///< m, the rolling window's side (rounded up to chunks)
  /// Memory cap: at most this many cells per grid (the mapper keeps two, the planner one plus
  /// 16 bytes of A* state per cell). A bounds grid that would exceed it becomes the largest
  /// square of chunks it allows around the sensor (as a rolling window would).
  long long max_cells = 4000000;
  /// Empty when valid, else "name: why".
  std::string validate() const;
};

class GridExtentPolicy {
 public:
  /// Throws std::invalid_argument naming the bad parameter.
  explicit GridExtentPolicy(GridExtentConfig config);

  /// The extent to use after an update that touched `known` (x, y of the changed area, e.g.
  /// ObstacleMapper::lastUpdateBounds(); it holds the sensor) seen from `sensor`, given the
  /// `current` extent. Returns `current` itself when it still serves: bounds mode while it
  /// contains `known`, rolling mode while the window's chunk-snapped origin stays.
  /// *capped (optional) tells whether the memory cap shaped the result.
  Eigen::AlignedBox2d next(const Eigen::AlignedBox2d& current, const Eigen::AlignedBox2d& known,
                           const Eigen::Vector2d& sensor, bool* capped = nullptr) const;

  /// Cells of a grid over `extent` at the configured resolution.
  long long cellsOf(const Eigen::AlignedBox2d& extent) const;

  const GridExtentConfig& config() const { return config_; }

 private:
  /// The square window of `side` m whose chunk-snapped origin puts `centre` nearest its middle.
  Eigen::AlignedBox2d windowAround(const Eigen::Vector2d& centre, double side) const;
  /// The largest window side (a multiple of the chunk) within the cap.
  double cappedSide() const;

  GridExtentConfig config_;
};

}  // namespace wheelchair_nav
