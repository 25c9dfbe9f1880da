#include "wheelchair_nav/planning/cell_traversability.hpp"

#include <sstream>

namespace wheelchair_nav {

std::string CellTraversability::validate() const {
  std::ostringstream why;
  if (occupied_threshold < 1 || occupied_threshold > 100)
    why << "occupied_threshold: must be in [1, 100], got " << occupied_threshold;
  return why.str();
}

}  // namespace wheelchair_nav
