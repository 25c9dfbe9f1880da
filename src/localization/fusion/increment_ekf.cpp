#include "wheelchair_nav/localization/fusion/increment_ekf.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace wheelchair_nav {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string formatNumber(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

/// "" when m is finite, symmetric and positive definite, else why not.
std::string covarianceProblem(const Matrix6d& m) {
  if (!m.allFinite()) return "not finite";
  const double scale = m.cwiseAbs().maxCoeff();
  if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) return "not symmetric";
  Eigen::LLT<Matrix6d> llt(m);
  if (llt.info() != Eigen::Success) return "not positive definite";
  return "";
}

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

const char* const kCovarianceKeys[4] = {"encoder_translation", "encoder_rotation", "icp_translation",
                                        "icp_rotation"};

const Matrix6d& covarianceByIndex(const MotionCovariances& c, int i) {
  switch (i) {
    case 0: return c.encoder_translation;
    case 1: return c.encoder_rotation;
    case 2: return c.icp_translation;
    default: return c.icp_rotation;
  }
}
Matrix6d& covarianceByIndex(MotionCovariances& c, int i) {
  return const_cast<Matrix6d&>(covarianceByIndex(static_cast<const MotionCovariances&>(c), i));
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Motion type and covariances

const char* motionTypeName(MotionType motion) {
  return motion == MotionType::kRotation ? "rotation" : "translation";
}

MotionType MotionTypeRule::classify(const Vector6d& increment) const {
  const double travel = increment.head<3>().norm();
  return std::abs(increment[kIncYaw]) > rotation_threshold_rad_per_m * travel + min_rotation_rad
             ? MotionType::kRotation
             : MotionType::kTranslation;
}

std::string MotionTypeRule::validate() const {
  if (!(std::isfinite(rotation_threshold_rad_per_m) && rotation_threshold_rad_per_m >= 0))
    return "rotation_threshold_rad_per_m: must be finite and >= 0";
  if (!(std::isfinite(min_rotation_rad) && min_rotation_rad >= 0)) return "min_rotation_rad: must be finite and >= 0";
  return "";
}

const Matrix6d& MotionCovariances::encoder(MotionType motion) const {
  return motion == MotionType::kRotation ? encoder_rotation : encoder_translation;
}
const Matrix6d& MotionCovariances::icp(MotionType motion) const {
  return motion == MotionType::kRotation ? icp_rotation : icp_translation;
}

std::string MotionCovariances::validate() const {
  for (int i = 0; i < 4; ++i) {
    const std::string problem = covarianceProblem(covarianceByIndex(*this, i));
    if (!problem.empty()) return std::string(kCovarianceKeys[i]) + ": " + problem;
  }
  return "";
}

// ---------------------------------------------------------------------------------------------
// YAML

MotionCovariances loadMotionCovariancesYaml(const std::string& path, CovarianceMetadata* metadata) {
  const std::string where = "motion covariances '" + path + "'";
  auto fail = [&](const std::string& key, const std::string& why) -> void {
    throw std::runtime_error(where + (key.empty() ? "" : ": key '" + key + "'") + ": " + why);
  };
  std::ifstream in(path);
  if (!in) fail("", "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    fail("", std::string("not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) fail("", "the file must be a YAML map");

  const std::set<std::string> known{kCovarianceKeys[0], kCovarianceKeys[1], kCovarianceKeys[2], kCovarianceKeys[3],
                                    "metadata"};
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (!known.count(key)) fail(key, "unknown key");
  }

  MotionCovariances out;
  for (int i = 0; i < 4; ++i) {
    const std::string key = kCovarianceKeys[i];
    const YAML::Node node = root[key];
    if (!node.IsDefined() || node.IsNull()) fail(key, "missing");
    if (!node.IsSequence() || node.size() != 36) fail(key, "expected a list of 36 numbers (row-major 6x6)");
    Matrix6d& m = covarianceByIndex(out, i);
    for (int k = 0; k < 36; ++k) {
      double v = 0.0;
      try {
        v = node[k].as<double>();
      } catch (const YAML::Exception&) {
        fail(key, "element " + std::to_string(k) + " is not a number");
      }
      m(k / 6, k % 6) = v;
    }
    const std::string problem = covarianceProblem(m);
    if (!problem.empty()) fail(key, problem);
  }

  if (metadata) metadata->clear();
  const YAML::Node meta = root["metadata"];
  if (meta.IsDefined() && !meta.IsNull()) {
    if (!meta.IsMap()) fail("metadata", "expected a map");
    for (const auto& entry : meta) {
      const std::string key = entry.first.as<std::string>();
      if (!entry.second.IsScalar()) fail("metadata." + key, "expected a scalar");
      if (metadata) (*metadata)[key] = entry.second.as<std::string>();
    }
  }
  return out;
}

void saveMotionCovariancesYaml(const std::string& path, const MotionCovariances& covariances,
                               const CovarianceMetadata& metadata) {
  const std::string where = "motion covariances '" + path + "'";
  const std::string problem = covariances.validate();
  if (!problem.empty()) throw std::runtime_error(where + ": " + problem);

  YAML::Emitter out;
  out.SetDoublePrecision(17);  // round-trips every double exactly
  out << YAML::Comment("EKF noise covariances (Mashali et al. V-A), per 30 Hz increment, row-major 6x6 in\n"
                       "increment order x y z [m] roll pitch yaw [rad]: encoder = W, icp = V.");
  out << YAML::BeginMap;
  for (int i = 0; i < 4; ++i) {
    const Matrix6d& m = covarianceByIndex(covariances, i);
    out << YAML::Key << kCovarianceKeys[i] << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int k = 0; k < 36; ++k) out << m(k / 6, k % 6);
    out << YAML::EndSeq;
  }
  if (!metadata.empty()) {
    out << YAML::Key << "metadata" << YAML::Value << YAML::BeginMap;
    for (const auto& entry : metadata) out << YAML::Key << entry.first << YAML::Value << entry.second;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  if (!out.good()) throw std::runtime_error(where + ": cannot encode: " + out.GetLastError());

  std::ofstream file(path);
  if (!file) throw std::runtime_error(where + ": cannot write the file");
  file << out.c_str() << "\n";
  if (!file) throw std::runtime_error(where + ": cannot write the file");
}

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

// ---------------------------------------------------------------------------------------------
// Filter

IncrementEkf::IncrementEkf(const IncrementEkfConfig& config) : config_(config) {
  const std::string problem = config_.validate();
  if (!problem.empty()) throw std::invalid_argument("IncrementEkfConfig: " + problem);
}

void IncrementEkf::reset() {
  state_.setZero();
  covariance_.setZero();
  has_prediction_ = false;
  disagreements_ = 0;
  recent_d2_[0].clear();
  recent_d2_[1].clear();
}

FusionResult IncrementEkf::predict(const Vector6d& encoder_increment, double intervals) {
  if (!encoder_increment.allFinite()) throw std::invalid_argument("IncrementEkf::predict: non-finite encoder increment");
  if (!(intervals >= 1.0) || !std::isfinite(intervals))
    throw std::invalid_argument("IncrementEkf::predict: intervals must be finite and >= 1");
  predicted_motion_ = config_.motion_rule.classify(encoder_increment);
  // Eq. 6 with F = d f(0, u, 0) / dS: eq. 7 is a function of the wheel travels u alone, not of
  // the previous increment, so F = 0 and P^ = W. The general form is kept so that the step
  // reads as the paper's and a model with memory would only change F.
  const Matrix6d F = Matrix6d::Zero();
  predicted_state_ = encoder_increment;
  // W is per calibrated interval; the encoders' errors add up over an interval `intervals` long.
  predicted_covariance_ = F * covariance_ * F.transpose() + intervals * config_.covariances.encoder(predicted_motion_);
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

double IncrementEkf::noiseScale(MotionType motion) const {
  const std::deque<double>& d2 = recent_d2_[motion == MotionType::kRotation ? 1 : 0];
  if (!config_.adaptive_noise || d2.size() < static_cast<size_t>(config_.adaptive_min_samples)) return 1.0;
  std::vector<double> sorted(d2.begin(), d2.end());
  const size_t mid = sorted.size() / 2;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(mid), sorted.end());
  // The median of chi-square(6) is 5.348: a consistent filter has scale 1.
  const double scale = sorted[mid] / 5.348120627;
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

  // Degenerate geometry (a corridor, a wall): only the eigen-directions of the registration's
  // information matrix that it constrains are measured, h(S) = U_c^T S; the prediction stands in
  // the others (changed only through its correlation with the measured ones).
  Eigen::MatrixXd U = Eigen::MatrixXd::Identity(6, 6);
  if (icp.has_information) {
    if (!icp.information.allFinite()) return rejected("non-finite information matrix");
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(0.5 * (icp.information + icp.information.transpose()));
    const double largest = eig.eigenvalues().maxCoeff();
    if (!(largest > 0)) return rejected("degenerate: information matrix has no positive eigenvalue");
    std::vector<int> constrained;
    for (int k = 0; k < 6; ++k)
      if (eig.eigenvalues()[k] > config_.degeneracy_threshold * largest) constrained.push_back(k);
    U.resize(6, static_cast<Eigen::Index>(constrained.size()));
    for (size_t c = 0; c < constrained.size(); ++c) U.col(static_cast<Eigen::Index>(c)) = eig.eigenvectors().col(constrained[c]);
  }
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
  const double scale = noiseScale(predicted_motion_);
  if (config_.adaptive_noise && m == 6) {
    std::deque<double>& d2 = recent_d2_[predicted_motion_ == MotionType::kRotation ? 1 : 0];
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

  state_ = fused;
  covariance_ = P;
  r.increment = fused;
  r.covariance = P;
  r.icp_used = true;
  r.rejection.clear();
  return r;
}

}  // namespace wheelchair_nav
