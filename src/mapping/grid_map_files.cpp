#include "wheelchair_nav/mapping/grid_map_files.hpp"

#include <fstream>

namespace wheelchair_nav {

bool saveMapServerFiles(const Grid2D& grid, const std::string& prefix) {
  std::ofstream pgm(prefix + ".pgm", std::ios::binary);
  if (!pgm) return false;
  pgm << "P5\n# wheelchair_nav obstacle map\n" << grid.width << " " << grid.height << "\n255\n";
  for (int y = grid.height - 1; y >= 0; --y) {  // image rows run top-down, grid rows bottom-up
    for (int x = 0; x < grid.width; ++x) {
      const int8_t v = grid.at({x, y});
      const unsigned char pixel = v < 0 ? 205 : (v >= 50 ? 0 : 254);
      pgm.put(static_cast<char>(pixel));
    }
  }
  if (!pgm) return false;
  const std::string image = prefix.substr(prefix.find_last_of('/') + 1) + ".pgm";
  std::ofstream yaml(prefix + ".yaml");
  if (!yaml) return false;
  yaml << "image: " << image << "\nresolution: " << grid.resolution << "\norigin: [" << grid.origin.x() << ", "
       << grid.origin.y() << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n";
  return static_cast<bool>(yaml);
}

}  // namespace wheelchair_nav
