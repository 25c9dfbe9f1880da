#pragma once
// The range checks of the config readers (the readXConfig templates), for any `Params` with
// get<T>(name, fallback) and fail(name, why): ParamReader (ROS parameters) and YamlParamReader
// (the shipped YAML read directly) then refuse the same values with the same words.
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace wheelchair_nav {

template <typename Params>
double positiveParam(const Params& p, const std::string& name, double fallback) {
  const double v = p.get(name, fallback);
  if (!(v > 0.0) || !std::isfinite(v)) p.fail(name, "must be finite and > 0, got " + std::to_string(v));
  return v;
}

template <typename Params>
double nonNegativeParam(const Params& p, const std::string& name, double fallback) {
  const double v = p.get(name, fallback);
  if (!(v >= 0.0) || !std::isfinite(v)) p.fail(name, "must be finite and >= 0, got " + std::to_string(v));
  return v;
}

template <typename Params>
std::string nonEmptyParam(const Params& p, const std::string& name, const std::string& fallback) {
  const std::string v = p.get(name, fallback);
  if (v.empty()) p.fail(name, "must not be empty");
  return v;
}

using NamedFrames = std::vector<std::pair<std::string, std::string>>;  ///< {parameter, frame}

/// {parameter, why} of the first empty or repeated frame (REP-105 needs distinct frames);
/// empty names when all are fine.
inline std::pair<std::string, std::string> frameClash(const NamedFrames& named_frames) {
  std::set<std::string> seen;
  for (const auto& [name, frame] : named_frames) {
    if (frame.empty()) return {name, "must not be empty"};
    if (!seen.insert(frame).second) return {name, "= '" + frame + "' is the same frame as another *_frame parameter"};
  }
  return {};
}

template <typename Params>
void requireUniqueFrames(const Params& p, const NamedFrames& named_frames) {
  const auto [name, why] = frameClash(named_frames);
  if (!name.empty()) p.fail(name, why);
}

/// A core validate() result, "key: why", as the failure naming that parameter.
template <typename Params>
void failOnProblem(const Params& p, const std::string& problem) {
  if (problem.empty()) return;
  const size_t colon = problem.find(": ");
  p.fail(problem.substr(0, colon), colon == std::string::npos ? problem : problem.substr(colon + 2));
}

}  // namespace wheelchair_nav
