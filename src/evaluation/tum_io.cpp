#include "wheelchair_nav/evaluation/tum_io.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "wheelchair_nav/common/atomic_file.hpp"

namespace wheelchair_nav {

namespace {

/// Shortest text that reads back to the same double, independent of the C locale.
std::string formatNumber(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

/// Parses one whole token as a double (locale-independent); false if anything is left over.
bool parseNumber(const std::string& token, double* value) {
  const char* begin = token.data();
  const char* end = token.data() + token.size();
  if (begin != end && *begin == '+') ++begin;  // from_chars rejects an explicit plus sign
  const auto result = std::from_chars(begin, end, *value);
  return result.ec == std::errc() && result.ptr == end;
}


}  // namespace

void writeTumTrajectory(const std::string& path, const std::vector<StampedPose2D>& trajectory) {
  std::ostringstream out;
  out << "# timestamp tx ty tz qx qy qz qw\n";
  for (const StampedPose2D& s : trajectory) {
    const double half_yaw = 0.5 * s.pose.yaw;
    out << formatNumber(s.t) << ' ' << formatNumber(s.pose.x) << ' ' << formatNumber(s.pose.y)
        << " 0 0 0 " << formatNumber(std::sin(half_yaw)) << ' ' << formatNumber(std::cos(half_yaw))
        << '\n';
  }
  writeFileAtomically(path, out.str());  // FileSaveError (a std::runtime_error) saying why
}

std::vector<StampedPose2D> readTumTrajectory(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("readTumTrajectory: cannot open '" + path + "'");
  std::vector<StampedPose2D> trajectory;
  std::string line;
  for (int line_number = 1; std::getline(in, line); ++line_number) {
    const auto comment = line.find('#');
    if (comment != std::string::npos) line.erase(comment);
    std::istringstream fields(line);
    std::vector<std::string> tokens;
    for (std::string token; fields >> token;) tokens.push_back(token);
    if (tokens.empty()) continue;

    const auto malformed = [&](const std::string& why) {
      return std::runtime_error("readTumTrajectory: " + path + ":" + std::to_string(line_number) +
                                ": " + why);
    };
    if (tokens.size() != 8) {
      throw malformed("expected 8 fields 'timestamp tx ty tz qx qy qz qw', got " +
                      std::to_string(tokens.size()));
    }
    double v[8];
    for (int k = 0; k < 8; ++k) {
      if (!parseNumber(tokens[k], &v[k])) throw malformed("field " + std::to_string(k + 1) +
                                                          " is not a number: '" + tokens[k] + "'");
    }
    const double qx = v[4], qy = v[5], qz = v[6], qw = v[7];
    if (qx == 0.0 && qy == 0.0 && qz == 0.0 && qw == 0.0) throw malformed("zero quaternion");
    StampedPose2D sample;
    sample.t = v[0];
    sample.pose.x = v[1];
    sample.pose.y = v[2];
    // Heading of the rotated x axis; this form does not need a unit quaternion.
    sample.pose.yaw = std::atan2(2.0 * (qw * qz + qx * qy), qw * qw + qx * qx - qy * qy - qz * qz);
    trajectory.push_back(sample);
  }
  if (in.bad()) throw std::runtime_error("readTumTrajectory: read error on '" + path + "'");
  return trajectory;
}

void writeErrorSeriesCsv(const std::string& path, const std::vector<ErrorSample>& series) {
  std::ostringstream out;
  out << "t,distance_m,pos_err_m,heading_err_deg\n";
  for (const ErrorSample& s : series) {
    out << formatNumber(s.t) << ',' << formatNumber(s.distance_m) << ',' << formatNumber(s.pos_err_m)
        << ',' << formatNumber(s.heading_err_deg) << '\n';
  }
  writeFileAtomically(path, out.str());
}

std::string trajectoryErrorsToJson(const TrajectoryErrors& errors, int indent) {
  const std::pair<const char*, double> fields[] = {
      {"final_pos_err_m", errors.final_pos_err_m},
      {"pos_err_pct", errors.pos_err_pct},
      {"max_pos_err_m", errors.max_pos_err_m},
      {"heading_err_deg", errors.heading_err_deg},
      {"heading_err_pct", errors.heading_err_pct},
      {"max_heading_err_deg", errors.max_heading_err_deg},
      {"ate_rmse_m", errors.ate_rmse_m},
      {"rpe_trans_per_m", errors.rpe_trans_per_m},
      {"rpe_rot_deg_per_m", errors.rpe_rot_deg_per_m},
      {"distance_m", errors.distance_m},
      {"rotation_deg", errors.rotation_deg},
  };
  const bool pretty = indent > 0;
  const std::string item_prefix = pretty ? "\n" + std::string(static_cast<size_t>(indent), ' ') : "";
  const char* separator = pretty ? ": " : ":";
  std::string json = "{";
  for (const auto& [key, value] : fields) {
    // JSON has no NaN/Infinity literals.
    json += item_prefix + '"' + key + '"' + separator +
            (std::isfinite(value) ? formatNumber(value) : std::string("null")) + ',';
  }
  json += item_prefix + "\"samples\"" + separator + std::to_string(errors.samples);
  json += pretty ? "\n}" : "}";
  return json;
}

}  // namespace wheelchair_nav
