#include "wheelchair_nav/evaluation/circle_fit.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>

namespace wheelchair_nav {

Eigen::Vector2d fitCircleCentre(const std::vector<Eigen::Vector2d>& points, double radius, const Eigen::Vector2d& viewpoint) {
  if (points.size() < 3) throw std::invalid_argument("fitCircleCentre: need at least 3 points");
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  Eigen::Vector2d c = centroid + radius * (centroid - viewpoint).normalized();
  for (int it = 0; it < 50; ++it) {
    Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
    Eigen::Vector2d g = Eigen::Vector2d::Zero();
    for (const auto& p : points) {
      const Eigen::Vector2d d = c - p;
      const double n = d.norm();
      if (n < 1e-9) continue;
      const Eigen::Vector2d J = d / n;  // d(|c - p| - r) / dc
      H += J * J.transpose();
      g += J * (n - radius);
    }
    const Eigen::Vector2d step = -H.ldlt().solve(g);
    c += step;
    if (step.norm() < 1e-6) break;
  }
  return c;
}

}  // namespace wheelchair_nav
