#include "wheelchair_nav/localization/encoder/encoder_self_calibration.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

namespace wheelchair_nav {

std::string EncoderSelfCalibrationConfig::validate() const {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!plausibleWheelbase(nominal_wheelbase_m))
    return "nominal_wheelbase_m: must be in [" + std::to_string(kMinWheelbaseM) + ", " + std::to_string(kMaxWheelbaseM) + "] m";
  if (!positive(max_interval_s)) return "max_interval_s: must be finite and > 0";
  if (!positive(max_wheel_speed)) return "max_wheel_speed: must be finite and > 0";
  if (!(std::isfinite(min_turning_rad) && min_turning_rad >= 0)) return "min_turning_rad: must be finite and >= 0";
  if (!(std::isfinite(min_straight_m) && min_straight_m >= 0)) return "min_straight_m: must be finite and >= 0";
  if (!positive(max_wheelbase_sigma)) return "max_wheelbase_sigma: must be finite and > 0";
  if (!positive(radius_ratio_prior_sigma)) return "radius_ratio_prior_sigma: must be finite and > 0";
  if (!positive(turn_onset_prior_sigma_rad)) return "turn_onset_prior_sigma_rad: must be finite and > 0";
  if (!positive(outlier_sigmas)) return "outlier_sigmas: must be finite and > 0";
  if (!positive(min_yaw_sigma_rad)) return "min_yaw_sigma_rad: must be finite and > 0";
  if (!positive(min_distance_sigma_m)) return "min_distance_sigma_m: must be finite and > 0";
  if (window_observations < 1) return "window_observations: must be >= 1";
  if (!positive(max_turn_sigma_rad)) return "max_turn_sigma_rad: must be finite and > 0";
  if (!positive(max_distance_sigma_m)) return "max_distance_sigma_m: must be finite and > 0";
  return "";
}

EncoderSelfCalibration::EncoderSelfCalibration(const EncoderSelfCalibrationConfig& config,
                                               const EncoderCalibration& assumed)
    : config_(config), assumed_(assumed) {
  std::string problem = config_.validate();
  if (problem.empty()) problem = assumed_.validate().empty() ? "" : "assumed." + assumed_.validate();
  if (!problem.empty()) throw std::invalid_argument("EncoderSelfCalibration: " + problem);
}

void EncoderSelfCalibration::clear() {
  n_ = outliers_ = 0;
  yaw_ = distance_ = Sums();
  yaw_window_ = distance_window_ = Window();
}

void EncoderSelfCalibration::interrupt() {
  commit(yaw_window_, yaw_, true);
  commit(distance_window_, distance_, false);
}

SelfCalibrationVerdict EncoderSelfCalibration::add(const Vector6d& encoder_increment, const Vector6d& icp_increment,
                                                   double interval_s, const IcpObservability& observable,
                                                   double onset_share) {
  SelfCalibrationVerdict verdict;
  auto refuse = [&](const std::string& why) {
    interrupt();  // the windows so far are still consistent sums of encoders and ICP
    verdict.refusal = why;
    return verdict;
  };
  if (!encoder_increment.allFinite() || !icp_increment.allFinite()) return refuse("non-finite increment");
  if (!(interval_s > 0.0) || interval_s > config_.max_interval_s) return refuse("interval out of range (a gap)");
  if (!observable.yaw && !observable.distance) return refuse("ICP constrains neither the turn nor the distance");
  const double b = config_.nominal_wheelbase_m;
  // The counters' travels, in nominal-radius metres.
  const WheelTravels travels = wheelTravelsFromArc(pose2DFromIncrement(encoder_increment), assumed_.wheelbase_scale * b);
  const double tl = travels.left_m / assumed_.left_radius_scale;
  const double tr = travels.right_m / assumed_.right_radius_scale;
  if (std::max(std::abs(tl), std::abs(tr)) > config_.max_wheel_speed * interval_s) return refuse("wheel speed implausible");
  if (std::abs(tl) + std::abs(tr) < 1e-5) return refuse("standing still");
  const double still = 1e-3 * std::max(std::abs(tl), std::abs(tr));
  if ((std::abs(tl) < still || std::abs(tr) < still) && std::max(std::abs(tl), std::abs(tr)) > 2e-3)
    return refuse("one counter still while the other wheel rolls (a stuck counter?)");
  const Pose2D icp_planar = pose2DFromIncrement(icp_increment);
  const WheelTravels icp_travels = wheelTravelsFromArc(icp_planar, b);

  auto take = [&](Window& window, Sums& sums, bool is_yaw, double measured) {
    window.tl += tl;
    window.tr += tr;
    window.u += std::isfinite(onset_share) ? onset_share : 0.0;
    window.measured += measured;
    if (++window.count >= config_.window_observations) commit(window, sums, is_yaw);
  };
  if (observable.yaw) take(yaw_window_, yaw_, true, icp_planar.yaw);
  else commit(yaw_window_, yaw_, true);
  // The distance fit only from straight driving: a turn on the spot says little of the scale,
  // and a wheel slipping there would say it wrong.
  const bool straight = std::abs(tr - tl) < 0.1 * std::abs(tr + tl);
  if (observable.distance && straight)
    take(distance_window_, distance_, false, 0.5 * (icp_travels.left_m + icp_travels.right_m));
  else commit(distance_window_, distance_, false);
  ++n_;
  verdict.learned = true;
  return verdict;
}

void EncoderSelfCalibration::commit(Window& window, Sums& sums, bool is_yaw) {
  if (window.count == 0) return;
  const Window w = window;
  window = Window();
  const Eigen::Vector3d a = is_yaw ? Eigen::Vector3d(w.tr, -w.tl, w.u) : Eigen::Vector3d(w.tr, w.tl, 0.0);
  if (converged()) {
    // A slipping wheel or a stuck counter disagrees with the learned model far beyond its
    // noise over a window, though not always over a frame.
    const Fit fit = solve();
    const double predicted = is_yaw ? a.dot(Eigen::Vector3d(fit.p, fit.q, fit.c))
                                    : 0.5 * (fit.s_r * w.tr + fit.s_l * w.tl);
    const double rms = is_yaw ? yawResidualRms() : distanceResidualRms();
    const double sigma = std::max(is_yaw ? config_.min_yaw_sigma_rad : config_.min_distance_sigma_m,
                                  std::isfinite(rms) ? rms : 0.0);
    const bool testable = is_yaw || fit.distance_fitted;
    if (testable && std::abs(w.measured - predicted) > config_.outlier_sigmas * sigma) {
      outliers_ += static_cast<size_t>(w.count);
      return;
    }
  }
  sums.aa += a * a.transpose();
  sums.am += a * w.measured;
  sums.mm += w.measured * w.measured;
  ++sums.windows;
  sums.observations += static_cast<size_t>(w.count);
  sums.turning_rad += std::abs(w.tr - w.tl) / config_.nominal_wheelbase_m;
  if (std::abs(w.tr - w.tl) < 0.1 * std::abs(w.tr + w.tl)) sums.straight_m += 0.5 * std::abs(w.tr + w.tl);
}

Eigen::Matrix3d EncoderSelfCalibration::turnPrior() const {
  // p - q = (rho - 1) q with q about 1 / b, and c about 0: the priors' information, weighed
  // against a window's yaw noise floor.
  const double sigma_difference = config_.radius_ratio_prior_sigma / config_.nominal_wheelbase_m;
  const Eigen::Vector3d difference(1.0, -1.0, 0.0);
  Eigen::Matrix3d prior = std::pow(config_.min_yaw_sigma_rad / sigma_difference, 2) * difference * difference.transpose();
  prior(2, 2) += std::pow(config_.min_yaw_sigma_rad / config_.turn_onset_prior_sigma_rad, 2);
  return prior;
}

EncoderSelfCalibration::Fit EncoderSelfCalibration::solve() const {
  Fit fit;
  // Turn: minimise sum (y - a.theta)^2 + the priors, theta = (p, q, c).
  const Sums& y = yaw_;
  if (y.windows < 3) return fit;
  const Eigen::Matrix3d N = y.aa + turnPrior();
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(N);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 1e-12 * ldlt.vectorD().maxCoeff())) return fit;
  const Eigen::Vector3d theta = ldlt.solve(y.am);
  fit.p = theta[0];
  fit.q = theta[1];
  fit.c = theta[2];
  if (!(fit.p > 0 && fit.q > 0) || !theta.allFinite()) return fit;
  fit.rho = fit.p / fit.q;
  const double rss = y.mm - 2 * theta.dot(y.am) + theta.dot(y.aa * theta);
  const double var_y = std::max(rss / std::max<double>(1.0, static_cast<double>(y.windows) - 3.0),
                                std::pow(config_.min_yaw_sigma_rad, 2));
  fit.turn_covariance = var_y * ldlt.solve(Eigen::Matrix3d::Identity());
  // Distance with the ratio fixed: ds = s_l z, z = (rho t_r + t_l) / 2.
  const Sums& d = distance_;
  const Eigen::Vector3d zr(0.5 * fit.rho, 0.5, 0.0);
  const double zz = zr.dot(d.aa * zr), zs = zr.dot(d.am);
  fit.distance_fitted = d.windows >= 2 && d.straight_m >= config_.min_straight_m && zz > 0;
  // Without enough straight driving seen by ICP the scale stays the assumed one; the turn model
  // (p, q, c) does not depend on it.
  fit.s_l = fit.distance_fitted ? zs / zz : 2.0 * assumed_.distanceScale() / (1.0 + fit.rho);
  fit.s_r = fit.rho * fit.s_l;
  fit.valid = std::isfinite(fit.s_l) && fit.s_l > 0;
  return fit;
}

double EncoderSelfCalibration::yawResidualRms() const {
  const Fit fit = solve();
  const Sums& y = yaw_;
  if (!fit.valid) return NAN;
  const Eigen::Vector3d theta(fit.p, fit.q, fit.c);
  const double rss = y.mm - 2 * theta.dot(y.am) + theta.dot(y.aa * theta);
  return std::sqrt(std::max(0.0, rss) / std::max<double>(1.0, static_cast<double>(y.windows) - 3.0));
}

double EncoderSelfCalibration::distanceResidualRms() const {
  const Fit fit = solve();
  const Sums& d = distance_;
  if (!fit.valid || !fit.distance_fitted) return NAN;
  const Eigen::Vector3d zr(0.5 * fit.rho, 0.5, 0.0);
  const double zz = zr.dot(d.aa * zr), zs = zr.dot(d.am);
  const double rss = d.mm - 2 * fit.s_l * zs + fit.s_l * fit.s_l * zz;
  return std::sqrt(std::max(0.0, rss) / static_cast<double>(d.windows - 1));
}

EncoderCalibration EncoderSelfCalibration::estimate() const {
  const Fit fit = solve();
  if (!fit.valid) return assumed_;
  EncoderCalibration c;
  const double b = config_.nominal_wheelbase_m;
  c.left_radius_scale = fit.s_l;
  c.right_radius_scale = fit.s_r;
  c.wheelbase_scale = (fit.s_l + fit.s_r) / ((fit.p + fit.q) * b);
  c.turn_onset_yaw_rad = fit.c;
  // Sigmas from the fits' residuals (windows taken as independent).
  const Eigen::Matrix3d& C = fit.turn_covariance;
  const double var_rho = (C(0, 0) - 2 * fit.rho * C(0, 1) + fit.rho * fit.rho * C(1, 1)) / (fit.q * fit.q);
  const Sums& d = distance_;
  const Eigen::Vector3d zr(0.5 * fit.rho, 0.5, 0.0);
  const double zz = zr.dot(d.aa * zr);
  const double var_sl = fit.distance_fitted ? std::pow(distanceResidualRms(), 2) / zz : 0.0;
  const double m = 0.5 * (fit.s_l + fit.s_r);
  const double var_m = var_sl * std::pow(0.5 * (1 + fit.rho), 2);
  const double sum = fit.p + fit.q, var_sum = C(0, 0) + C(1, 1) + 2 * C(0, 1);
  c.radius_ratio_sigma = std::sqrt(std::max(0.0, var_rho));
  c.distance_scale_sigma = std::sqrt(std::max(0.0, var_m));
  c.wheelbase_scale_sigma = c.wheelbase_scale * std::sqrt(std::max(0.0, var_m / (m * m) + var_sum / (sum * sum)));
  c.turn_onset_yaw_sigma = std::sqrt(std::max(0.0, C(2, 2)));
  if (!c.validate().empty()) return assumed_;
  return c;
}

bool EncoderSelfCalibration::converged() const {
  // The turn model is what the blind turns need; the distance scale joins when it is fitted.
  if (yaw_.turning_rad < config_.min_turning_rad) return false;
  const Fit fit = solve();
  if (!fit.valid) return false;
  const EncoderCalibration c = estimate();
  return c.wheelbase_scale_sigma > 0 && c.wheelbase_scale_sigma <= config_.max_wheelbase_sigma;
}

}  // namespace wheelchair_nav
