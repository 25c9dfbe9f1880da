#pragma once
// The covariance calibrator's parameter names: where the four matrices go and how they are
// estimated (CovarianceCalibrationOptions).
#include <string>

#include "wheelchair_nav/common/same_named_members.hpp"
#include "wheelchair_nav/localization/fusion/covariance_calibration.hpp"
#include "wheelchair_nav/localization/fusion/motion_type_rule_config_reader.hpp"

namespace wheelchair_nav {

struct CovarianceCalibratorConfig {
  CovarianceCalibratorConfig() {
    // The uncalibrated chair's error is mostly systematic: counting the bias in (mean squared
    // error) is what makes the filter distrust the encoders where they are wrong.
    options.include_bias = true;
    options.window = 15;  // increments; see CovarianceCalibrationOptions::window
  }
  std::string output_file = "calibration.yaml";
  CovarianceCalibrationOptions options;
};

/// `Params` as for readIcpConfig() (ParamReader or YamlParamReader).
template <typename Params>
CovarianceCalibratorConfig readCovarianceCalibratorConfig(const Params& p) {
  CovarianceCalibratorConfig c;
  CovarianceCalibrationOptions& o = c.options;
  c.output_file = p.nonEmpty("output_file", c.output_file);
  WHEELCHAIR_NAV_READ_SAME_NAMED(p, o, min_samples, include_bias, window);
  o.motion_rule = readMotionTypeRule(p, o.motion_rule);
  p.require(o.validate());
  return c;
}

}  // namespace wheelchair_nav
