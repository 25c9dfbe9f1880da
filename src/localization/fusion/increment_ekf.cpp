#include "wheelchair_nav/localization/fusion/increment_ekf.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "wheelchair_nav/localization/fusion/axis_observation.hpp"

namespace wheelchair_nav {
namespace {

std::string formatNumber(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Configuration

const char* measurementCovarianceSourceName(MeasurementCovarianceSource source) {
  switch (source) {
    case MeasurementCovarianceSource::kRegistration: return "registration";
    case MeasurementCovarianceSource::kMax: return "max";
    default: return "calibrated";
  }
}

bool parseMeasurementCovarianceSource(const std::string& name, MeasurementCovarianceSource* out) {
  for (auto source : {MeasurementCovarianceSource::kCalibrated, MeasurementCovarianceSource::kRegistration,
                      MeasurementCovarianceSource::kMax}) {
    if (name == measurementCovarianceSourceName(source)) {
      *out = source;
      return true;
    }
  }
  return false;
}

std::string IncrementEkfConfig::validate() const {
  if (!(covariance_interval_s > 0.0) || !std::isfinite(covariance_interval_s))
    return "covariance_interval: must be finite and > 0";
  std::string problem = covariances.validate();
  if (!problem.empty()) return "covariances." + problem;
  problem = motion_rule.validate();
  if (!problem.empty()) return "motion_rule." + problem;
  if (!(std::isfinite(registration_covariance_scale) && registration_covariance_scale > 0))
    return "registration_covariance_scale: must be finite and > 0";
  if (!(min_inlier_ratio >= 0 && min_inlier_ratio <= 1)) return "min_inlier_ratio: must be in [0, 1]";
  if (!(max_fitness > 0)) return "max_fitness: must be > 0 (+inf disables the gate)";
  if (!(gate_probability > 0 && gate_probability < 1)) return "gate_probability: must be in (0, 1)";
  if (!(degeneracy_threshold >= 0 && degeneracy_threshold < 1)) return "degeneracy_threshold: must be in [0, 1)";
  if (encoder_suspect_after < 0) return "encoder_suspect_after: must be >= 0 (0 disables)";
  if (adaptive_window < 1) return "adaptive_window: must be >= 1";
  if (adaptive_min_samples < 1 || adaptive_min_samples > adaptive_window)
    return "adaptive_min_samples: must be in [1, adaptive_window]";
  if (!(std::isfinite(adaptive_max_scale) && adaptive_max_scale >= 1)) return "adaptive_max_scale: must be finite and >= 1";
  return "";
}

// ---------------------------------------------------------------------------------------------
// Filter

IncrementEkf::IncrementEkf(const IncrementEkfConfig& config) : config_(config) {
  const std::string problem = config_.validate();
  if (!problem.empty()) throw std::invalid_argument("IncrementEkfConfig: " + problem);
  full_rank_ = config_.fused_directions == FusedDirections::kPlanar ? 3 : 6;
  for (int m = 1; m < static_cast<int>(chi2_median_.size()); ++m) chi2_median_[m] = chiSquareQuantile(0.5, m);
}

void IncrementEkf::reset() {
  state_.setZero();
  covariance_.setZero();
  has_prediction_ = false;
  disagreements_ = 0;
  for (auto& by_rank : recent_d2_)
    for (auto& d2 : by_rank) d2.clear();
}

FusionResult IncrementEkf::predict(const Vector6d& encoder_increment, double intervals) {
  if (!encoder_increment.allFinite()) throw std::invalid_argument("IncrementEkf::predict: non-finite encoder increment");
  if (!(intervals >= 1.0) || !std::isfinite(intervals))
    throw std::invalid_argument("IncrementEkf::predict: intervals must be finite and >= 1");
  // W is per calibrated interval; the encoders' errors add up over an interval `intervals` long.
  return predictWith(encoder_increment,
                     intervals * config_.covariances.encoder(config_.motion_rule.classify(encoder_increment)));
}

FusionResult IncrementEkf::predictWith(const Vector6d& encoder_increment, const Matrix6d& encoder_covariance) {
  if (!encoder_increment.allFinite()) throw std::invalid_argument("IncrementEkf::predict: non-finite encoder increment");
  if (!encoder_covariance.allFinite()) throw std::invalid_argument("IncrementEkf::predict: non-finite encoder covariance");
  predicted_motion_ = config_.motion_rule.classify(encoder_increment);
  // Eq. 6 with F = d f(0, u, 0) / dS: eq. 7 is a function of the wheel travels u alone, not of
  // the previous increment, so F = 0 and P^ = W. The general form is kept so that the step
  // reads as the paper's and a model with memory would only change F.
  const Matrix6d F = Matrix6d::Zero();
  predicted_state_ = encoder_increment;
  predicted_covariance_ = F * covariance_ * F.transpose() + 0.5 * (encoder_covariance + encoder_covariance.transpose());
  has_prediction_ = true;
  state_ = predicted_state_;
  covariance_ = predicted_covariance_;

  FusionResult r;
  r.increment = predicted_state_;
  r.covariance = predicted_covariance_;
  r.motion = predicted_motion_;
  r.rejection = "prediction only";
  return r;
}

FusionResult IncrementEkf::fuse(const Vector6d& encoder_increment, const IcpMeasurement& icp, double intervals) {
  predict(encoder_increment, intervals);
  return update(icp);
}

std::string IncrementEkf::measurementCovariance(const IcpMeasurement& icp, MotionType motion, Matrix6d* V) const {
  const Matrix6d& calibrated = config_.covariances.icp(motion);
  if (config_.measurement_covariance == MeasurementCovarianceSource::kCalibrated) {
    *V = calibrated;
    return "";
  }
  if (!icp.has_covariance) return "no registration covariance";
  if (!icp.covariance.allFinite()) return "non-finite registration covariance";
  // Symmetrised: a covariance that went through float64[36] need not be exactly symmetric.
  const Matrix6d registration =
      0.5 * config_.registration_covariance_scale * (icp.covariance + icp.covariance.transpose());
  if (config_.measurement_covariance == MeasurementCovarianceSource::kRegistration) {
    *V = registration;
    return "";
  }
  // kMax: with calibrated = L L^T, whiten the registration covariance, clamp its eigenvalues
  // at 1 (the whitened calibrated one) and colour back: the result bounds both from above.
  const Eigen::LLT<Matrix6d> llt(calibrated);
  const Matrix6d L = llt.matrixL();
  const Matrix6d Linv = L.triangularView<Eigen::Lower>().solve(Matrix6d::Identity());
  const Matrix6d whitened = Linv * registration * Linv.transpose();
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(0.5 * (whitened + whitened.transpose()));
  const Vector6d clamped = eig.eigenvalues().cwiseMax(1.0);
  *V = L * eig.eigenvectors() * clamped.asDiagonal() * eig.eigenvectors().transpose() * L.transpose();
  return "";
}

double IncrementEkf::windowScale(MotionType motion, int directions) const {
  const std::deque<double>& d2 = recent_d2_[motion == MotionType::kRotation ? 1 : 0][directions];
  if (d2.size() < static_cast<size_t>(config_.adaptive_min_samples)) return 0.0;
  std::vector<double> sorted(d2.begin(), d2.end());
  const size_t mid = sorted.size() / 2;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(mid), sorted.end());
  // Over the chi-square median for that many dof: a consistent filter has scale 1.
  return sorted[mid] / chi2_median_[directions];
}

double IncrementEkf::noiseScale(MotionType motion, int directions) const {
  if (!config_.adaptive_noise || directions < 1 || directions > full_rank_) return 1.0;
  double scale = windowScale(motion, directions);
  if (scale == 0.0 && directions != full_rank_) scale = windowScale(motion, full_rank_);
  if (scale == 0.0) return 1.0;
  return std::clamp(scale, 1.0 / config_.adaptive_max_scale, config_.adaptive_max_scale);
}

FusionResult IncrementEkf::update(const IcpMeasurement& icp) {
  if (!has_prediction_) throw std::logic_error("IncrementEkf::update: no prediction to update (call predict first)");
  has_prediction_ = false;

  FusionResult r;
  r.increment = predicted_state_;
  r.covariance = predicted_covariance_;
  r.motion = predicted_motion_;
  state_ = predicted_state_;
  covariance_ = predicted_covariance_;
  auto rejected = [&r](const std::string& why) {
    r.rejection = why;
    return r;
  };

  // Quality gates of the registration itself.
  if (!icp.converged) return rejected("not converged");
  if (!icp.increment.allFinite()) return rejected("non-finite increment");
  if (!std::isfinite(icp.inlier_ratio)) return rejected("non-finite inlier ratio");
  if (!std::isfinite(icp.fitness)) return rejected("non-finite fitness");
  if (icp.inlier_ratio < config_.min_inlier_ratio)
    return rejected("inlier ratio " + formatNumber(icp.inlier_ratio) + " below " + formatNumber(config_.min_inlier_ratio));
  if (icp.fitness > config_.max_fitness)
    return rejected("fitness " + formatNumber(icp.fitness) + " m^2 above " + formatNumber(config_.max_fitness));

  Matrix6d V;
  const std::string v_problem = measurementCovariance(icp, predicted_motion_, &V);
  if (!v_problem.empty()) return rejected(v_problem);

  Eigen::MatrixXd U;
  const std::string subspace_problem =
      measuredSubspace(icp.has_information, icp.information, config_.fused_directions, config_.degeneracy_threshold, &U);
  if (!subspace_problem.empty()) return rejected(subspace_problem);
  const int m = static_cast<int>(U.cols());
  r.constrained_directions = m;
  r.constrained_fraction = (U * U.transpose()).diagonal();
  if (m == 0) return rejected("degenerate: no constrained direction");

  const Eigen::MatrixXd H = U.transpose();  // m x 6
  const Eigen::VectorXd innovation = H * incrementDifference(icp.increment, predicted_state_);
  Eigen::MatrixXd Vc = H * V * H.transpose();
  if (Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (Vc + Vc.transpose())).eigenvalues().minCoeff() <
      -1e-12 * Vc.cwiseAbs().maxCoeff())
    return rejected("measurement covariance not positive semi-definite");
  auto innovationCovariance = [&](double inflation) {
    const Eigen::MatrixXd S = inflation * H * predicted_covariance_ * H.transpose() + Vc;
    return Eigen::LLT<Eigen::MatrixXd>(0.5 * (S + S.transpose()));
  };
  Eigen::LLT<Eigen::MatrixXd> S_llt = innovationCovariance(1.0);
  if (S_llt.info() != Eigen::Success) return rejected("innovation covariance not positive definite");

  const double raw_d2 = innovation.dot(S_llt.solve(innovation));
  if (!std::isfinite(raw_d2)) return rejected("non-finite innovation");
  // Covariance matching: the level of W and V from the recent innovations (this one included
  // only after it is used, so that it is judged against the past).
  const double scale = noiseScale(predicted_motion_, m);
  if (config_.adaptive_noise) {
    std::deque<double>& d2 = recent_d2_[predicted_motion_ == MotionType::kRotation ? 1 : 0][m];
    d2.push_back(raw_d2);
    if (d2.size() > static_cast<size_t>(config_.adaptive_window)) d2.pop_front();
  }
  r.noise_scale = scale;
  Vc *= scale;
  const double prediction_scale = scale;
  S_llt = innovationCovariance(prediction_scale);
  r.mahalanobis2 = raw_d2 / scale;
  if (config_.mahalanobis_gate) {
    const double gate = chiSquareQuantile(config_.gate_probability, m);
    if (r.mahalanobis2 <= gate) {
      disagreements_ = 0;
    } else {
      r.disagreements = ++disagreements_;
      const std::string why = "Mahalanobis distance^2 " + formatNumber(r.mahalanobis2) + " above " +
                              formatNumber(gate) + " (" + std::to_string(m) + " dof)";
      if (config_.encoder_suspect_after == 0 || disagreements_ < config_.encoder_suspect_after) return rejected(why);
      // A registration that passes every quality gate, again and again, against one prediction
      // after another: the encoders are wrong. Fading factor d^2 / m: the expected d^2 is m.
      r.encoders_suspect = true;
      r.prediction_inflation = r.mahalanobis2 / m;
      S_llt = innovationCovariance(prediction_scale * r.prediction_inflation);
      if (S_llt.info() != Eigen::Success) return rejected(why + "; inflated innovation covariance not positive definite");
    }
  }

  // Eq. 8. K = P^ H^T S^-1 = (S^-1 H P^)^T since P^ and S are symmetric; Joseph form of P so
  // that it stays symmetric positive semi-definite with any gain.
  const Matrix6d P_hat = prediction_scale * r.prediction_inflation * predicted_covariance_;
  const Eigen::MatrixXd K = S_llt.solve(H * P_hat).transpose();  // 6 x m
  Vector6d fused = predicted_state_ + K * innovation;
  for (int i = kIncRoll; i <= kIncYaw; ++i) fused[i] = normalizeAngle(fused[i]);
  const Matrix6d I_KH = Matrix6d::Identity() - K * H;
  Matrix6d P = I_KH * P_hat * I_KH.transpose() + K * Vc * K.transpose();
  P = 0.5 * (P + P.transpose());

  // What the registration says of the distance and the turn without the encoders' say on them
  // (the learning's teacher; the other axes are not learned, so not computed on every frame).
  const Eigen::VectorXd measured = H * (predicted_state_ + incrementDifference(icp.increment, predicted_state_));
  for (int a : {kIncX, kIncYaw}) {
    const AxisObservation seen = observeAxisWithoutItsPrediction(predicted_state_, P_hat, H, measured, Vc, a);
    r.axis_alone[a] = seen.value;
    r.axis_alone_sigma[a] = seen.sigma;
  }

  state_ = fused;
  covariance_ = P;
  r.increment = fused;
  r.covariance = P;
  r.icp_used = true;
  r.rejection.clear();
  return r;
}

}  // namespace wheelchair_nav
