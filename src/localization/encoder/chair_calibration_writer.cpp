// Writing the learned calibration into a chair profile (saveChairCalibration): the profile's
// lines kept byte for byte, the block replaced; the file is written atomically
// (common/atomic_file.hpp), so a failed save leaves the file saved before intact.
#include <charconv>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "wheelchair_nav/common/atomic_file.hpp"
#include "wheelchair_nav/localization/encoder/chair_profile.hpp"

namespace wheelchair_nav {

const char* const kChairCalibrationMarker =
    "# --- learned calibration (written by the self-calibration; absent: the nominal geometry) ---";

namespace {

/// Shortest text that reads back as exactly `v`, always with a decimal point or exponent.
std::string formatNumber(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const unsigned char u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (u < 0x20 || u == 0x7f) {
      char esc[8];
      std::snprintf(esc, sizeof(esc), "\\x%02x", u);
      out += esc;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

bool isTopLevelKeyLine(const std::string& line) {
  return !line.empty() && line[0] != ' ' && line[0] != '\t' && line[0] != '#' && line[0] != '\r' && line[0] != '\n';
}

/// The profile `text` (read from `source`) with `calibration` as its block; throws naming `path`
/// (the file it goes to).
std::string profileWithCalibration(const std::string& text, const std::string& source, const std::string& path,
                                   const EncoderCalibration& calibration,
                                   const std::map<std::string, std::string>& metadata) {
  const auto fail = [&path](const std::string& why) -> std::runtime_error {
    return std::runtime_error("chair profile '" + path + "': cannot save the calibration: " + why);
  };
  if (const std::string problem = calibration.validate(); !problem.empty()) throw fail("calibration." + problem);
  for (const auto& [key, value] : metadata) {
    (void)value;
    if (key.empty() || key.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") !=
                           std::string::npos)
      throw fail("metadata key '" + key + "' must be letters, digits, '_' or '-'");
  }
  parseChairProfile(text, source);  // the profile must be good before we touch it

  // Everything before the `calibration:` line is kept byte for byte; the block must be last.
  std::string header;
  size_t block_start = std::string::npos;
  size_t pos = 0;
  while (pos < text.size()) {
    const size_t end = text.find('\n', pos);
    const size_t next = end == std::string::npos ? text.size() : end + 1;
    const std::string line = text.substr(pos, next - pos);
    if (block_start == std::string::npos) {
      if (line.rfind("calibration:", 0) == 0) block_start = pos;
    } else if (isTopLevelKeyLine(line)) {
      throw fail("the calibration block must be the file's last, but '" +
                 line.substr(0, line.find_first_of("\r\n")) + "' follows it");
    }
    pos = next;
  }
  if (block_start != std::string::npos) {
    header = text.substr(0, block_start);
  } else {
    header = text;
    if (!header.empty() && header.back() != '\n') header += '\n';
    if (header.find(std::string(kChairCalibrationMarker, 0, 26)) == std::string::npos)
      header += std::string(kChairCalibrationMarker) + "\n";
  }

  std::ostringstream block;
  block << "calibration:\n"
        << "  wheelbase_scale: " << formatNumber(calibration.wheelbase_scale) << "\n"
        << "  left_radius_scale: " << formatNumber(calibration.left_radius_scale) << "\n"
        << "  right_radius_scale: " << formatNumber(calibration.right_radius_scale) << "\n"
        << "  wheelbase_scale_sigma: " << formatNumber(calibration.wheelbase_scale_sigma) << "\n"
        << "  radius_ratio_sigma: " << formatNumber(calibration.radius_ratio_sigma) << "\n"
        << "  distance_scale_sigma: " << formatNumber(calibration.distance_scale_sigma) << "\n"
        << "  turn_onset_yaw: " << formatNumber(calibration.turn_onset_yaw_rad) << "   # rad, at each turn on the spot\n"
        << "  turn_onset_yaw_sigma: " << formatNumber(calibration.turn_onset_yaw_sigma) << "\n"
        << "  metadata: {";
  bool first = true;
  for (const auto& [key, value] : metadata) {
    block << (first ? "" : ", ") << key << ": " << quoted(value);
    first = false;
  }
  block << "}\n";
  const std::string updated = header + block.str();
  ChairProfile check;
  try {
    check = parseChairProfile(updated, path);
  } catch (const std::runtime_error& e) {
    throw fail(std::string("the result would not load: ") + e.what());
  }
  if (!check.has_calibration || check.calibration_metadata != metadata) throw fail("the written block does not read back");
  return updated;
}

}  // namespace

void saveChairCalibration(const std::string& path, const EncoderCalibration& calibration,
                          const std::map<std::string, std::string>& metadata) {
  const std::string text = readChairProfileText(path);
  writeFileAtomically(path, profileWithCalibration(text, path, path, calibration, metadata));
}

void saveChairCalibrationAs(const std::string& chair_file, const std::string& output,
                            const EncoderCalibration& calibration, const std::map<std::string, std::string>& metadata) {
  if (output.empty() || output == chair_file) return saveChairCalibration(chair_file, calibration, metadata);
  // Another file: the profile's lines, then the calibration block, composed before the output
  // is touched (a profile that cannot be read leaves the output as it was).
  const std::string text = readChairProfileText(chair_file);
  writeFileAtomically(output, profileWithCalibration(text, chair_file, output, calibration, metadata));
}

}  // namespace wheelchair_nav
