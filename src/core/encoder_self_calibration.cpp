#include "wheelchair_nav/core/encoder_self_calibration.hpp"

#include <cmath>
#include <stdexcept>

namespace wheelchair_nav {

std::string EncoderSelfCalibrationConfig::validate() const {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(nominal_wheelbase_m)) return "nominal_wheelbase_m: must be finite and > 0";
  if (!positive(max_interval_s)) return "max_interval_s: must be finite and > 0";
  if (!positive(max_wheel_speed)) return "max_wheel_speed: must be finite and > 0";
  if (!(std::isfinite(min_turning_rad) && min_turning_rad >= 0)) return "min_turning_rad: must be finite and >= 0";
  if (!(std::isfinite(min_straight_m) && min_straight_m >= 0)) return "min_straight_m: must be finite and >= 0";
  if (!positive(max_wheelbase_sigma)) return "max_wheelbase_sigma: must be finite and > 0";
  if (!positive(outlier_sigmas)) return "outlier_sigmas: must be finite and > 0";
  if (!positive(min_yaw_sigma_rad)) return "min_yaw_sigma_rad: must be finite and > 0";
  if (!positive(min_distance_sigma_m)) return "min_distance_sigma_m: must be finite and > 0";
  if (window_observations < 1) return "window_observations: must be >= 1";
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
  n_ = outliers_ = windows_ = 0;
  turning_rad_ = straight_m_ = 0;
  rr_ = rl_ = ll_ = ry_ = ly_ = yy_ = rs_ = ls_ = ss_ = 0;
  pending_ = 0;
  pending_tl_ = pending_tr_ = pending_yaw_ = pending_ds_ = 0;
}

SelfCalibrationVerdict EncoderSelfCalibration::add(const Vector6d& encoder_increment, const Vector6d& icp_increment,
                                                   double interval_s) {
  SelfCalibrationVerdict verdict;
  auto refuse = [&](const std::string& why) {
    commitWindow();  // the window so far is still one consistent sum of encoders and ICP
    verdict.refusal = why;
    return verdict;
  };
  if (!encoder_increment.allFinite() || !icp_increment.allFinite()) return refuse("non-finite increment");
  if (!(interval_s > 0.0) || interval_s > config_.max_interval_s) return refuse("interval out of range (a gap)");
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
  const double ds = 0.5 * (icp_travels.left_m + icp_travels.right_m);
  const double dyaw = icp_planar.yaw;

  pending_tl_ += tl;
  pending_tr_ += tr;
  pending_yaw_ += dyaw;
  pending_ds_ += ds;
  if (++pending_ >= config_.window_observations) commitWindow();
  verdict.learned = true;
  return verdict;
}

void EncoderSelfCalibration::commitWindow() {
  if (pending_ == 0) return;
  const double tl = pending_tl_, tr = pending_tr_, y = pending_yaw_, s = pending_ds_;
  const int count = pending_;
  pending_ = 0;
  pending_tl_ = pending_tr_ = pending_yaw_ = pending_ds_ = 0;
  if (converged()) {
    // A slipping wheel or a stuck counter disagrees with the learned model far beyond its
    // noise over a window, though not always over a frame.
    const Fit fit = solve();
    const double yaw_sigma = std::max(config_.min_yaw_sigma_rad, yawResidualRms());
    const double ds_sigma = std::max(config_.min_distance_sigma_m, distanceResidualRms());
    if (std::abs(y - (fit.p * tr - fit.q * tl)) > config_.outlier_sigmas * yaw_sigma ||
        std::abs(s - 0.5 * (fit.s_r * tr + fit.s_l * tl)) > config_.outlier_sigmas * ds_sigma) {
      outliers_ += static_cast<size_t>(count);
      return;
    }
  }
  n_ += static_cast<size_t>(count);
  turning_rad_ += std::abs(tr - tl) / config_.nominal_wheelbase_m;
  if (std::abs(tr - tl) < 0.1 * std::abs(tr + tl)) straight_m_ += 0.5 * std::abs(tr + tl);
  rr_ += tr * tr;
  rl_ += tr * tl;
  ll_ += tl * tl;
  ry_ += tr * y;
  ly_ += tl * y;
  yy_ += y * y;
  rs_ += tr * s;
  ls_ += tl * s;
  ss_ += s * s;
  ++windows_;
}

EncoderSelfCalibration::Fit EncoderSelfCalibration::solve() const {
  Fit fit;
  // Yaw: minimise sum (y - p t_r + q t_l)^2; normal equations [rr -rl; -rl ll] [p q]' = [ry -ly]'.
  const double det = rr_ * ll_ - rl_ * rl_;
  if (windows_ < 3 || !(det > 1e-12 * (rr_ * ll_)) || !(det > 0)) return fit;
  fit.p = (ll_ * ry_ - rl_ * ly_) / det;
  fit.q = (rl_ * ry_ - rr_ * ly_) / det;
  if (!(fit.p > 0 && fit.q > 0)) return fit;
  fit.rho = fit.p / fit.q;
  // Distance with the ratio fixed: ds = s_l z, z = (rho t_r + t_l) / 2.
  const double zz = 0.25 * (fit.rho * fit.rho * rr_ + 2 * fit.rho * rl_ + ll_);
  const double zs = 0.5 * (fit.rho * rs_ + ls_);
  if (!(zz > 0)) return fit;
  fit.s_l = zs / zz;
  fit.s_r = fit.rho * fit.s_l;
  fit.valid = std::isfinite(fit.s_l) && fit.s_l > 0;
  return fit;
}

double EncoderSelfCalibration::yawResidualRms() const {
  const Fit fit = solve();
  if (!fit.valid || windows_ < 3) return NAN;
  // RSS = yy - 2 theta.b + theta' N theta with theta = (p, q), a = (t_r, -t_l).
  const double p = fit.p, q = fit.q;
  const double rss = yy_ - 2 * (p * ry_ - q * ly_) + (p * p * rr_ - 2 * p * q * rl_ + q * q * ll_);
  return std::sqrt(std::max(0.0, rss) / static_cast<double>(windows_ - 2));
}

double EncoderSelfCalibration::distanceResidualRms() const {
  const Fit fit = solve();
  if (!fit.valid || windows_ < 3) return NAN;
  const double zz = 0.25 * (fit.rho * fit.rho * rr_ + 2 * fit.rho * rl_ + ll_);
  const double zs = 0.5 * (fit.rho * rs_ + ls_);
  const double rss = ss_ - 2 * fit.s_l * zs + fit.s_l * fit.s_l * zz;
  return std::sqrt(std::max(0.0, rss) / static_cast<double>(windows_ - 1));
}

EncoderCalibration EncoderSelfCalibration::estimate() const {
  const Fit fit = solve();
  if (!fit.valid) return assumed_;
  EncoderCalibration c;
  const double b = config_.nominal_wheelbase_m;
  c.left_radius_scale = fit.s_l;
  c.right_radius_scale = fit.s_r;
  c.wheelbase_scale = (fit.s_l + fit.s_r) / ((fit.p + fit.q) * b);
  // Sigmas from the fits' residuals (windows taken as independent).
  const double det = rr_ * ll_ - rl_ * rl_;
  const double var_y = std::pow(yawResidualRms(), 2);
  const double c_pp = var_y * ll_ / det, c_qq = var_y * rr_ / det, c_pq = var_y * rl_ / det;  // inverse of [rr -rl; -rl ll]
  const double var_rho = (c_pp - 2 * fit.rho * c_pq + fit.rho * fit.rho * c_qq) / (fit.q * fit.q);
  const double zz = 0.25 * (fit.rho * fit.rho * rr_ + 2 * fit.rho * rl_ + ll_);
  const double var_sl = std::pow(distanceResidualRms(), 2) / zz;
  const double m = 0.5 * (fit.s_l + fit.s_r);
  const double var_m = var_sl * std::pow(0.5 * (1 + fit.rho), 2);
  const double sum = fit.p + fit.q, var_sum = c_pp + c_qq + 2 * c_pq;
  c.radius_ratio_sigma = std::sqrt(std::max(0.0, var_rho));
  c.distance_scale_sigma = std::sqrt(std::max(0.0, var_m));
  c.wheelbase_scale_sigma = c.wheelbase_scale * std::sqrt(std::max(0.0, var_m / (m * m) + var_sum / (sum * sum)));
  if (!c.validate().empty()) return assumed_;
  return c;
}

bool EncoderSelfCalibration::converged() const {
  if (turning_rad_ < config_.min_turning_rad || straight_m_ < config_.min_straight_m) return false;
  const Fit fit = solve();
  if (!fit.valid) return false;
  const EncoderCalibration c = estimate();
  return c.wheelbase_scale_sigma > 0 && c.wheelbase_scale_sigma <= config_.max_wheelbase_sigma;
}

}  // namespace wheelchair_nav
