#pragma once
// calibrate_from_bag --search: a coordinate descent over the ICP parameters on a recorded run
// with ground truth, scoring the ICP-only trajectory by its relative errors per metre against
// the encoders' (lower is better), among settings whose p95 time per frame stays within a
// budget; and the YAML the nodelet loads the result from.
#include <cmath>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "wheelchair_nav/evaluation/recorded_run.hpp"
#include "wheelchair_nav/localization/encoder/encoder_odometry.hpp"
#include "wheelchair_nav/localization/fusion/increment_ekf.hpp"
#include "wheelchair_nav/localization/icp/icp_config.hpp"

namespace wheelchair_nav {

/// One candidate of the search: its score and cost.
struct IcpSearchTrial {
  double score = INFINITY;  ///< ICP-only relative errors / the encoders' (translation + rotation)
  double ms_p95 = NAN;
  double rpe_trans = NAN, rpe_rot = NAN;
};

/// The ICP settings run offline over the first `frames` frames of the run.
IcpSearchTrial evaluateIcpSettings(const RecordedRun& run, const EncoderOdometryConfig& encoder, const IcpConfig& icp,
                                   const IncrementEkfConfig& ekf, size_t frames);

/// One searched parameter: its name in icp_odometry.yaml, the values tried, and how to set it.
struct IcpSearchDimension {
  std::string name;
  std::vector<double> values;
  std::function<void(IcpConfig&, double)> set;
  std::function<double(const IcpConfig&)> get;
};

/// Stride, correspondence distance, iterations, convergence thresholds and keyframe policy.
std::vector<IcpSearchDimension> icpSearchDimensions();

/// The best settings found from `start`, one dimension after the other; every trial logged.
IcpConfig searchIcpParameters(const RecordedRun& run, const EncoderOdometryConfig& encoder, IcpConfig start,
                              const IncrementEkfConfig& ekf, size_t frames, double budget_ms, std::ostream& log);

/// The registration keys of icp_odometry.yaml, as icp_odometry.launch loads them after the
/// defaults (arg calibrated); `source` says where they come from. Throws std::runtime_error
/// when the file cannot be written.
void writeIcpCalibrationYaml(const std::string& path, const IcpConfig& config, const std::string& source);

}  // namespace wheelchair_nav
