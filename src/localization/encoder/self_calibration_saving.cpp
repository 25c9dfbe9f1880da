#include "wheelchair_nav/localization/encoder/self_calibration_saving.hpp"

#include <ctime>
#include <exception>

#include "wheelchair_nav/localization/encoder/chair_profile.hpp"

namespace wheelchair_nav {

bool saveSelfCalibration(const EncoderSelfCalibration& learned, const std::string& chair_file,
                         const std::string& output, std::string* message) {
  if (!learned.converged()) {
    *message = "no calibration saved: the self-calibration has not converged yet";
    return false;
  }
  const std::string path = output.empty() ? chair_file : output;
  const EncoderCalibration c = learned.estimate();
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof(date), "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
  try {
    saveChairCalibrationAs(chair_file, output, c,
                           {{"source", "ekf_correction self-calibration"}, {"date", date},
                            {"observations", std::to_string(learned.observations())},
                            {"distance_observations", std::to_string(learned.distanceObservations())},
                            {"outliers", std::to_string(learned.outliers())}});
  } catch (const std::exception& e) {
    *message = std::string("saving the calibration failed: ") + e.what();
    return false;
  }
  *message = "calibration saved to " + path + ": " + describeCalibration(c);
  return true;
}

}  // namespace wheelchair_nav
