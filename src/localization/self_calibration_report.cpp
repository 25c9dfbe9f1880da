#include "wheelchair_nav/localization/self_calibration_report.hpp"

#include <cstdio>
#include <ctime>
#include <stdexcept>

#include "wheelchair_nav/localization/encoder/chair_profile.hpp"

namespace wheelchair_nav {

namespace {

/// "1.1144 +- 0.0012" with `digits` decimals.
std::string withSigma(double value, double sigma, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f +- %.*f", digits, value, digits, sigma);
  return text;
}

constexpr int kRows = 6;
const char* const kRowNames[kRows] = {"wheelbase scale",    "radius ratio (R/L)", "distance scale",
                                      "obs turn/dist/outl", "turning / straight", "converged"};

std::string cell(const OfflineSelfCalibrationStats& st, int row) {
  const EncoderCalibration& c = st.estimate;
  switch (row) {
    case 0: return withSigma(c.wheelbase_scale, c.wheelbase_scale_sigma, 4);
    case 1: return withSigma(c.radiusRatio(), c.radius_ratio_sigma, 5);
    case 2: return withSigma(c.distanceScale(), c.distance_scale_sigma, 4) + (st.distance_fitted ? "" : " (assumed)");
    case 3: return std::to_string(st.observations) + " / " + std::to_string(st.distance_observations) + " / " +
                   std::to_string(st.outliers);
    case 4: {
      char text[64];
      std::snprintf(text, sizeof text, "%.1f rad / %.1f m", st.turning_rad, st.straight_m);
      return text;
    }
    default: return st.converged ? "yes" : "no";
  }
}

std::string tableLine(const std::string& name, const std::string& learned, const std::string& motion_capture) {
  char line[256];
  std::snprintf(line, sizeof line, "  %-20s %-28s %s\n", name.c_str(), learned.c_str(), motion_capture.c_str());
  return line;
}

}  // namespace

std::string selfCalibrationTable(const OfflineSelfCalibrationStats& learned,
                                 const OfflineSelfCalibrationStats* motion_capture) {
  std::string table = tableLine("", "self-calibration (ICP)", motion_capture ? "motion capture (truth)" : "");
  for (int row = 0; row < kRows; ++row)
    table += tableLine(kRowNames[row], cell(learned, row), motion_capture ? cell(*motion_capture, row) : "");
  return table;
}

JsonObject selfCalibrationJson(const OfflineSelfCalibrationStats& st) {
  const EncoderCalibration& c = st.estimate;
  const auto number = [](double value) { return JsonValue::number(value, 8); };
  JsonObject j;
  j.add("converged", st.converged)
      .add("wheelbase_scale", number(c.wheelbase_scale))
      .add("wheelbase_scale_sigma", number(c.wheelbase_scale_sigma))
      .add("radius_ratio", number(c.radiusRatio()))
      .add("radius_ratio_sigma", number(c.radius_ratio_sigma))
      .add("distance_scale", number(c.distanceScale()))
      .add("distance_scale_sigma", number(c.distance_scale_sigma))
      .add("distance_fitted", st.distance_fitted)
      .add("left_radius_scale", number(c.left_radius_scale))
      .add("right_radius_scale", number(c.right_radius_scale))
      .add("observations", st.observations)
      .add("distance_observations", st.distance_observations)
      .add("outliers", st.outliers)
      .add("turning_rad", number(st.turning_rad))
      .add("straight_m", number(st.straight_m));
  return j;
}

void saveSelfCalibratedChair(const std::string& chair_path, const std::string& output_path,
                             const EncoderCalibration& calibration, const OfflineSelfCalibrationStats& learned,
                             const std::string& bag) {
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
  // A copy of the profile's lines unless the same file, written atomically (the output saved
  // before stays when it fails).
  saveChairCalibrationAs(chair_path, output_path, calibration,
                         {{"source", "calibrate_from_bag --self-calibrate"}, {"bag", bag}, {"date", date},
                          {"observations", std::to_string(learned.observations)},
                          {"distance_observations", std::to_string(learned.distance_observations)},
                          {"outliers", std::to_string(learned.outliers)}});
}

}  // namespace wheelchair_nav
