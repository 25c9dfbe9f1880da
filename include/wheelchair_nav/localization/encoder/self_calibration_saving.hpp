#pragma once
// Saving what the self-calibration learned into the chair profile (the `calibration:` block),
// with where it came from.
#include <string>

#include "wheelchair_nav/localization/encoder/encoder_self_calibration.hpp"

namespace wheelchair_nav {

/// Writes `learned`'s estimate into `output` (a copy of the profile at `chair_file`; the profile
/// itself when `output` is empty), stamped with the date (UTC) and the observation counts.
/// False when it has not converged or the file cannot be written; *message says what happened.
bool saveSelfCalibration(const EncoderSelfCalibration& learned, const std::string& chair_file,
                         const std::string& output, std::string* message);

}  // namespace wheelchair_nav
