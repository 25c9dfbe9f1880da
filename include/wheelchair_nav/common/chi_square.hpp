#pragma once
// Chi-square quantiles for the innovation gates (integer dof, closed form).

namespace wheelchair_nav {

/// Upper-tail quantile of the chi-square distribution: x with P(X <= x) = probability, for
/// 1 <= dof <= 6 (exact closed-form CDF for integer dof, inverted by bisection).
/// Throws std::invalid_argument outside 0 < probability < 1 or the dof range.
double chiSquareQuantile(double probability, int dof);

}  // namespace wheelchair_nav
