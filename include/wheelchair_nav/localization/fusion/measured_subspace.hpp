#pragma once
// Which directions of an ICP increment the EKF measures: the fused axes (all six, or the
// planar three) minus the directions a degenerate scene (a corridor, a wall) leaves
// undetermined, from the registration's information matrix.
#include <string>

#include <Eigen/Core>

#include "wheelchair_nav/common/increment.hpp"

namespace wheelchair_nav {

/// Which increment axes the ICP measures in the filter.
///  kAll:    all six (x y z roll pitch yaw), the paper's.
///  kPlanar: x, y and yaw only, with z, roll and pitch the registration's nuisance parameters
///           (the floor fixes them; eq. 7 predicts them zero, so fusing them adds innovations
///           that say nothing about the planar odometry, whose covariances only a calibration
///           floor sets). The degeneracy test then asks how well the planar motion is
///           determined with the other three free: the Schur complement of the information.
enum class FusedDirections { kAll, kPlanar };

/// "all" | "planar".
const char* fusedDirectionsName(FusedDirections directions);
/// False (and *out untouched) for any other name.
bool parseFusedDirections(const std::string& name, FusedDirections* out);

/// Fills *U (6 x m, orthonormal columns) with the directions a registration measures: the
/// eigen-directions of the information about the fused axes (with the other axes free: the
/// Schur complement) above degeneracy_threshold times the largest eigenvalue. Without
/// information, all fused axes. Returns "" or why nothing can be measured.
std::string measuredSubspace(bool has_information, const Matrix6d& information, FusedDirections directions,
                             double degeneracy_threshold, Eigen::MatrixXd* U);

}  // namespace wheelchair_nav
