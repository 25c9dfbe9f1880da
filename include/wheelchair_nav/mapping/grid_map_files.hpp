#pragma once
// map_server's on-disk format: a trinary PGM (free 254, occupied 0, unknown 205, top row
// first) and its YAML (image, resolution, origin, thresholds), so a saved map loads with
// `rosrun map_server map_server F.yaml`.
#include <string>

#include "wheelchair_nav/mapping/grid2d.hpp"

namespace wheelchair_nav {

/// Writes prefix.pgm and prefix.yaml; false when a file cannot be written.
bool saveMapServerFiles(const Grid2D& grid, const std::string& prefix);

}  // namespace wheelchair_nav
