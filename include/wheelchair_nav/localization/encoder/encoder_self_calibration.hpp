#pragma once
// Learns the chair's systematic encoder errors (EncoderCalibration: UMBmark types A and B)
// online, without ground truth, from the ICP increments the EKF accepted as well conditioned.
// Each increment gives the wheel travels the counters measured (t_l, t_r, in nominal-radius
// metres) and what the chair really did, from ICP (arc length ds, turn dyaw). The arc model
// with effective radii s_l, s_r and wheelbase s_b * b, and casters that twist the chair by c at
// each turn on the spot (u: the increment's share of a turn onset, TurnOnsetTracker), is
//   dyaw = p t_r - q t_l + c u,  p = s_r / (s_b b), q = s_l / (s_b b)      (linear in p, q, c)
//   ds   = (s_r t_r + s_l t_l) / 2 = s_l (rho t_r + t_l) / 2,  rho = s_r / s_l = p / q
// so two least-squares fits on running sums learn them: the turns fix p + q (the wheelbase),
// straight driving p - q (the radius ratio), and the distances the scale. ICP's yaw is the
// precise part: the radius ratio comes from it, not from the distances.
#include <Eigen/Core>
#include <cstddef>
#include <string>

#include "wheelchair_nav/localization/encoder/encoder_calibration.hpp"
#include "wheelchair_nav/common/increment.hpp"

namespace wheelchair_nav {

struct EncoderSelfCalibrationConfig {
  double nominal_wheelbase_m = kNominalWheelbaseM;  ///< the chair profile's
  /// Observations longer than this [s] (dropped frames, a gap) are not learned from.
  double max_interval_s = 0.1;
  /// Wheel speeds above this [m/s] are a glitch, not a motion.
  double max_wheel_speed = 3.0;
  /// The estimate is used (converged()) once ICP saw this much turning (sum of the nominal
  /// turn angles [rad]: the first turn it sees fixes the wheelbase well enough) ...
  double min_turning_rad = 1.0;
  /// ... and the wheelbase scale's one-sigma uncertainty is below this.
  double max_wheelbase_sigma = 0.01;
  /// The distance scale is fitted once ICP saw this much straight driving [m] (the assumed
  /// scale until then).
  double min_straight_m = 2.0;
  /// Prior on the radius ratio (1 +- this, one sigma) until straight driving fixes it: without
  /// it the first turns alone could not be used (they fix p + q, not p - q).
  double radius_ratio_prior_sigma = 0.01;
  /// Prior on the casters' onset turn (0 +- this [rad], one sigma) until turns fix it.
  double turn_onset_prior_sigma_rad = 0.035;
  /// After convergence, a summed window whose yaw or distance residual exceeds this many
  /// residual sigmas is an outlier (a slipping wheel, a stuck counter) and is not learned.
  double outlier_sigmas = 5.0;
  /// Floors of the windows' residual sigmas for that test [rad, m], so that a near-perfect
  /// fit does not refuse everything.
  double min_yaw_sigma_rad = 1e-3;
  double min_distance_sigma_m = 3e-3;
  /// Consecutive observations summed into one before the fits: ICP's per-frame errors against
  /// a keyframe telescope (they cancel over a keyframe's frames), the sums' do much less.
  int window_observations = 10;
  /// An increment's turn [rad] and distance [m] count as measured by ICP (IcpObservability)
  /// when the registration fixes them this well with the encoders silent on them
  /// (FusionResult::axis_alone_sigma: the encoders' other axes, e.g. no sideways motion, do
  /// resolve a turn that a wall seen as a strip couples with a sideways shift). About a tenth
  /// of a turning frame (0.5 rad/s at 30 Hz) and of a driving one (0.3 m/s).
  double max_turn_sigma_rad = 2e-3;
  double max_distance_sigma_m = 1e-3;
  /// "" when valid, else "name: why".
  std::string validate() const;
};

/// Why an observation was not learned from ("" when it was taken into a window being summed;
/// a window that turns out an outlier is dropped whole and counted in outliers()).
struct SelfCalibrationVerdict {
  bool learned = false;
  std::string refusal;
};

/// Which of ICP's planar figures an increment may teach: a view of the floor alone fixes
/// neither the turn nor the distance, one wall the turn but not the travel along it.
struct IcpObservability {
  bool yaw = true;
  bool distance = true;
};

class EncoderSelfCalibration {
 public:
  /// Throws std::invalid_argument with config.validate()'s message. `assumed`: the geometry the
  /// encoder increments fed to add() were integrated with (the loaded calibration, or nominal).
  explicit EncoderSelfCalibration(const EncoderSelfCalibrationConfig& config,
                                  const EncoderCalibration& assumed = EncoderCalibration());

  /// One accepted increment over `interval_s`: the encoder increment (as integrated with
  /// `assumed`) and ICP's (base frame); `observable` says which of ICP's figures to learn from.
  /// `onset_share`: the increment's share of a turn onset (TurnOnsetTracker::share).
  SelfCalibrationVerdict add(const Vector6d& encoder_increment, const Vector6d& icp_increment, double interval_s,
                             const IcpObservability& observable = IcpObservability(), double onset_share = 0.0);

  /// The next observation does not follow the last one (one was not learned from): the
  /// windows summed so far are closed.
  void interrupt();

  /// Enough turning and straight driving in the turn fit and a tight enough wheelbase estimate
  /// (the distance scale is the assumed one until straight driving seen by ICP fits it).
  bool converged() const;
  bool distanceFitted() const { return solve().distance_fitted; }
  /// The current estimate with its sigmas: `assumed` until the fits are solvable.
  EncoderCalibration estimate() const;
  const EncoderCalibration& assumed() const { return assumed_; }

  /// Observations taken (into a window), in the yaw and the distance fit, and in windows
  /// dropped as outliers.
  size_t taken() const { return n_; }
  size_t observations() const { return yaw_.observations; }
  size_t distanceObservations() const { return distance_.observations; }
  size_t outliers() const { return outliers_; }
  /// Turning [rad] and straight driving [m] in the yaw fit's windows, straight driving in the
  /// distance fit's.
  double turningRad() const { return yaw_.turning_rad; }
  double straightM() const { return yaw_.straight_m; }
  double distanceStraightM() const { return distance_.straight_m; }
  size_t windows() const { return yaw_.windows; }
  /// RMS residuals of the two fits (yaw [rad], distance [m]) per summed window.
  double yawResidualRms() const;
  double distanceResidualRms() const;

  /// Forgets the data (not the assumed geometry).
  void clear();

 private:
  /// Running sums of one fit over windows of consecutive observations: the regressors
  /// a = (t_r, -t_l, u) for the turn, (t_r, t_l, -) for the distance, and the measured m.
  struct Sums {
    Eigen::Matrix3d aa = Eigen::Matrix3d::Zero();
    Eigen::Vector3d am = Eigen::Vector3d::Zero();
    double mm = 0;
    size_t windows = 0, observations = 0;
    double turning_rad = 0, straight_m = 0;
  };
  struct Window {
    int count = 0;
    double tl = 0, tr = 0, u = 0, measured = 0;
  };
  struct Fit {
    double p = 0, q = 0, c = 0, rho = 1, s_l = 1, s_r = 1;
    Eigen::Matrix3d turn_covariance = Eigen::Matrix3d::Zero();  ///< of (p, q, c)
    bool valid = false;
    bool distance_fitted = false;  ///< false: the assumed distance scale
  };
  Fit solve() const;
  Eigen::Matrix3d turnPrior() const;
  void commit(Window& window, Sums& sums, bool is_yaw);

  EncoderSelfCalibrationConfig config_;
  EncoderCalibration assumed_;
  size_t n_ = 0, outliers_ = 0;
  Sums yaw_, distance_;
  Window yaw_window_, distance_window_;
};

}  // namespace wheelchair_nav
