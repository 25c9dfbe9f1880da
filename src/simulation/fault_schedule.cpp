#include "wheelchair_nav/simulation/fault_schedule.hpp"

#include <cmath>
#include <stdexcept>

namespace wheelchair_nav {

namespace {
constexpr FaultType kAll[] = {
    FaultType::kDepthDropout,     FaultType::kDepthFrozen,       FaultType::kDepthNan,
    FaultType::kDepthEmpty,       FaultType::kDepthWrongFrame,   FaultType::kDepthFutureStamp,
    FaultType::kDepthPastStamp,   FaultType::kDepthBurst,        FaultType::kEncoderDropout,
    FaultType::kEncoderStuckWheel, FaultType::kEncoderJump,
    FaultType::kEncoderOutOfOrder, FaultType::kEncoderFutureStamp, FaultType::kObstacleCameraBlind, FaultType::kExtrinsicLate,    FaultType::kClockBack,
    FaultType::kClockPause,
};

double parseNumber(const std::string& text, const std::string& spec) {
  size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(value) || value < 0.0)
    throw std::invalid_argument("fault '" + spec + "': '" + text + "' is not a number >= 0");
  return value;
}
}  // namespace

const char* toString(FaultType type) {
  switch (type) {
    case FaultType::kDepthDropout: return "depth_dropout";
    case FaultType::kDepthFrozen: return "depth_frozen";
    case FaultType::kDepthNan: return "depth_nan";
    case FaultType::kDepthEmpty: return "depth_empty";
    case FaultType::kDepthWrongFrame: return "depth_wrong_frame";
    case FaultType::kDepthFutureStamp: return "depth_future_stamp";
    case FaultType::kDepthPastStamp: return "depth_past_stamp";
    case FaultType::kDepthBurst: return "depth_burst";
    case FaultType::kEncoderDropout: return "encoder_dropout";
    case FaultType::kEncoderStuckWheel: return "encoder_stuck_wheel";
    case FaultType::kEncoderJump: return "encoder_jump";
    case FaultType::kEncoderOutOfOrder: return "encoder_out_of_order";
    case FaultType::kEncoderFutureStamp: return "encoder_future_stamp";
    case FaultType::kObstacleCameraBlind: return "obstacle_camera_blind";
    case FaultType::kExtrinsicLate: return "extrinsic_late";
    case FaultType::kClockBack: return "clock_back";
    case FaultType::kClockPause: return "clock_pause";
  }
  return "unknown";
}

std::vector<std::string> faultTypeNames() {
  std::vector<std::string> names;
  for (FaultType t : kAll) names.emplace_back(toString(t));
  return names;
}

Fault parseFault(const std::string& spec) {
  const auto first = spec.find(':');
  const auto second = first == std::string::npos ? std::string::npos : spec.find(':', first + 1);
  if (second == std::string::npos || spec.find(':', second + 1) != std::string::npos)
    throw std::invalid_argument("fault '" + spec + "': expected type:start:duration");
  const std::string name = spec.substr(0, first);
  Fault fault{FaultType::kDepthDropout};
  bool known = false;
  for (FaultType t : kAll)
    if (name == toString(t)) fault.type = t, known = true;
  if (!known) throw std::invalid_argument("fault '" + spec + "': unknown type '" + name + "'");
  fault.start = parseNumber(spec.substr(first + 1, second - first - 1), spec);
  fault.duration = parseNumber(spec.substr(second + 1), spec);
  return fault;
}

bool FaultSchedule::active(FaultType type, double t) const {
  for (const Fault& f : faults_)
    if (f.type == type && t >= f.start && t < f.start + f.duration) return true;
  return false;
}

bool FaultSchedule::fire(FaultType type, double t) {
  fired_.resize(faults_.size(), false);
  for (size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    if (f.type == type && !fired_[i] && t >= f.start) {
      fired_[i] = true;
      return true;
    }
  }
  return false;
}

}  // namespace wheelchair_nav
