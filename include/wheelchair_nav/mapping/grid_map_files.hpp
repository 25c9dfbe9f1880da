#pragma once
// map_server's on-disk format: a trinary PGM (free 254, occupied 0, unknown 205, top row
// first) and its YAML (image, resolution, origin, thresholds), so a saved map loads with
// `rosrun map_server map_server F.yaml`. Saves are atomic (common/atomic_file.hpp): a save that
// fails throws FileSaveError naming the file and why, and the map saved before stays intact.
#include <string>

#include "wheelchair_nav/common/atomic_file.hpp"
#include "wheelchair_nav/mapping/grid2d.hpp"

namespace octomap {
class OcTree;
}

namespace wheelchair_nav {

/// Writes prefix.pgm and prefix.yaml, both or neither; throws FileSaveError.
void saveMapServerFiles(const Grid2D& grid, const std::string& prefix);

/// The obstacle mapper's ~save_map: prefix.bt (the OctoMap, octomap's binary format) and
/// prefix.yaml + prefix.pgm, all or none. A bad prefix (savePathProblem) is refused before
/// anything is written. Throws FileSaveError saying why; returns the files written.
std::string saveObstacleMapFiles(const octomap::OcTree& tree, const Grid2D& grid, const std::string& prefix);

}  // namespace wheelchair_nav
