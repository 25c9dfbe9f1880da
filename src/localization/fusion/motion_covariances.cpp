#include "wheelchair_nav/localization/fusion/motion_covariances.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "wheelchair_nav/common/atomic_file.hpp"

namespace wheelchair_nav {
namespace {

/// "" when m is finite, symmetric and positive definite, else why not.
std::string covarianceProblem(const Matrix6d& m) {
  if (!m.allFinite()) return "not finite";
  const double scale = m.cwiseAbs().maxCoeff();
  if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) return "not symmetric";
  Eigen::LLT<Matrix6d> llt(m);
  if (llt.info() != Eigen::Success) return "not positive definite";
  return "";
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

  try {
    writeFileAtomically(path, std::string(out.c_str()) + "\n");
  } catch (const FileSaveError& e) {
    throw std::runtime_error(where + ": cannot write the file: " + e.reason());
  }
}

}  // namespace wheelchair_nav
