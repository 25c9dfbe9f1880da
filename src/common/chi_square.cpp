#include "wheelchair_nav/common/chi_square.hpp"

#include <cmath>
#include <stdexcept>

namespace wheelchair_nav {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// P(X > x) for X ~ chi-square(dof), integer dof >= 1. Even dof: a Poisson sum; odd dof:
/// erfc plus a finite series. Computing the upper tail directly keeps precision for p -> 1.
double chiSquareSurvival(double x, int dof) {
  if (x <= 0.0) return 1.0;
  const double half = 0.5 * x;
  if (dof % 2 == 0) {
    double term = 1.0, sum = 1.0;
    for (int j = 1; j < dof / 2; ++j) {
      term *= half / j;
      sum += term;
    }
    return std::exp(-half) * sum;
  }
  double sum = 0.0;
  double term = std::sqrt(x);  // x^(j - 1/2) / (1 * 3 * ... * (2j - 1)) for j = 1
  for (int j = 1; j <= (dof - 1) / 2; ++j) {
    sum += term;
    term *= x / (2 * j + 1);
  }
  return std::erfc(std::sqrt(half)) + std::sqrt(2.0 / kPi) * std::exp(-half) * sum;
}

}  // namespace

double chiSquareQuantile(double probability, int dof) {
  if (!(probability > 0 && probability < 1)) throw std::invalid_argument("chiSquareQuantile: probability must be in (0, 1)");
  if (dof < 1 || dof > 6) throw std::invalid_argument("chiSquareQuantile: dof must be in [1, 6]");
  const double tail = 1.0 - probability;
  double lo = 0.0, hi = 1.0;
  while (chiSquareSurvival(hi, dof) > tail) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chiSquareSurvival(mid, dof) > tail ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace wheelchair_nav
