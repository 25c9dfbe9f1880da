#pragma once
// Where a round obstacle is from the part of it a camera saw (bench avoid's mapped centre).
#include <Eigen/Core>
#include <vector>

namespace wheelchair_nav {

/// Centre of a circle of known radius through `points` (least squares on |p - c| - r, Gauss-
/// Newton), started behind the points as seen from `viewpoint`: a camera sees the near side of
/// an obstacle, and the far-side solution is the other minimum. Needs >= 3 points
/// (std::invalid_argument otherwise).
Eigen::Vector2d fitCircleCentre(const std::vector<Eigen::Vector2d>& points, double radius,
                                const Eigen::Vector2d& viewpoint);

}  // namespace wheelchair_nav
