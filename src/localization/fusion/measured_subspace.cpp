#include "wheelchair_nav/localization/fusion/measured_subspace.hpp"

#include <Eigen/Eigenvalues>
#include <vector>

namespace wheelchair_nav {

const char* fusedDirectionsName(FusedDirections directions) {
  return directions == FusedDirections::kPlanar ? "planar" : "all";
}

bool parseFusedDirections(const std::string& name, FusedDirections* out) {
  if (name == "all") *out = FusedDirections::kAll;
  else if (name == "planar") *out = FusedDirections::kPlanar;
  else return false;
  return true;
}

std::string measuredSubspace(bool has_information, const Matrix6d& information, FusedDirections directions,
                             double degeneracy_threshold, Eigen::MatrixXd* U) {
  // The fused axes, and the information about them with the other axes free (the Schur
  // complement: what the registration says of the fused axes whatever it made of the others).
  const bool planar = directions == FusedDirections::kPlanar;
  const std::vector<int> fused = planar ? std::vector<int>{kIncX, kIncY, kIncYaw} : std::vector<int>{0, 1, 2, 3, 4, 5};
  const std::vector<int> free_axes = planar ? std::vector<int>{kIncZ, kIncRoll, kIncPitch} : std::vector<int>{};
  const int n = static_cast<int>(fused.size());
  Eigen::MatrixXd embed = Eigen::MatrixXd::Zero(6, n);  // fused-axis coordinates -> increment axes
  for (int k = 0; k < n; ++k) embed(fused[k], k) = 1.0;
  if (!has_information) {
    *U = embed;
    return "";
  }
  if (!information.allFinite()) return "non-finite information matrix";
  const Matrix6d info = 0.5 * (information + information.transpose());
  Eigen::MatrixXd marginal(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) marginal(a, b) = info(fused[a], fused[b]);
  if (!free_axes.empty()) {
    const int f = static_cast<int>(free_axes.size());
    Eigen::MatrixXd cross(n, f), nuisance(f, f);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < f; ++b) cross(a, b) = info(fused[a], free_axes[b]);
    for (int a = 0; a < f; ++a)
      for (int b = 0; b < f; ++b) nuisance(a, b) = info(free_axes[a], free_axes[b]);
    // Pseudo-inverse: a nuisance direction the registration did not determine carries nothing.
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> nuisance_eig(nuisance);
    const double nuisance_largest = nuisance_eig.eigenvalues().maxCoeff();
    Eigen::VectorXd inverse_eigenvalues = Eigen::VectorXd::Zero(f);
    for (int k = 0; k < f; ++k)
      if (nuisance_eig.eigenvalues()[k] > 1e-12 * nuisance_largest) inverse_eigenvalues[k] = 1.0 / nuisance_eig.eigenvalues()[k];
    const Eigen::MatrixXd nuisance_pinv =
        nuisance_eig.eigenvectors() * inverse_eigenvalues.asDiagonal() * nuisance_eig.eigenvectors().transpose();
    marginal -= cross * nuisance_pinv * cross.transpose();
  }
  // Degenerate geometry (a corridor, a wall): only the eigen-directions the registration
  // constrains are measured, h(S) = U^T S; the prediction stands in the others (changed only
  // through its correlation with the measured ones).
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (marginal + marginal.transpose()));
  const double largest = eig.eigenvalues().maxCoeff();
  if (!(largest > 0)) return "degenerate: information matrix has no positive eigenvalue";
  std::vector<int> constrained;
  for (int k = 0; k < n; ++k)
    if (eig.eigenvalues()[k] > degeneracy_threshold * largest) constrained.push_back(k);
  U->resize(6, static_cast<Eigen::Index>(constrained.size()));
  for (size_t c = 0; c < constrained.size(); ++c)
    U->col(static_cast<Eigen::Index>(c)) = embed * eig.eigenvectors().col(constrained[c]);
  return "";
}

}  // namespace wheelchair_nav
