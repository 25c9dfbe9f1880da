#pragma once
// The checked reads every parameter reader offers (ParamReader: ROS parameters;
// YamlParamReader: the same YAML files read directly), so a core readXConfig() validates a
// value the same way online and offline. `Reader` provides get<T>(name, fallback) and
// fail(name, why) (throws).
#include <cmath>
#include <initializer_list>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace wheelchair_nav {

/// One entry of a "name:topic[:frame]" list parameter (ParamChecks::namedTopics).
struct NamedTopic {
  std::string name, topic;
  std::string frame;  ///< the optional third field, else empty
};

/// The first of `named_frames` (name, frame) that is empty or repeats an earlier frame, as
/// {name, why}; {"", ""} when they are all present and different.
inline std::pair<std::string, std::string> frameConflict(
    const std::vector<std::pair<std::string, std::string>>& named_frames) {
  std::set<std::string> seen;
  for (const auto& [name, frame] : named_frames) {
    if (frame.empty()) return {name, "must not be empty"};
    if (!seen.insert(frame).second) return {name, "= '" + frame + "' is the same frame as another *_frame parameter"};
  }
  return {"", ""};
}

template <typename Reader>
class ParamChecks {
 public:
  double positive(const std::string& name, double fallback) const {
    const double v = self().get(name, fallback);
    if (!(v > 0.0) || !std::isfinite(v)) self().fail(name, "must be finite and > 0, got " + std::to_string(v));
    return v;
  }
  double nonNegative(const std::string& name, double fallback) const {
    const double v = self().get(name, fallback);
    if (!(v >= 0.0) || !std::isfinite(v)) self().fail(name, "must be finite and >= 0, got " + std::to_string(v));
    return v;
  }
  std::string nonEmpty(const std::string& name, const std::string& fallback) const {
    const std::string v = self().get(name, fallback);
    if (v.empty()) self().fail(name, "must not be empty");
    return v;
  }
  /// A time to wait for a tf transform, in [0, 1] s: the wait blocks the callback queue it
  /// runs on (the controller's sends no command while it waits), so a longer one is absurd.
  double tfWait(const std::string& name, double fallback) const {
    const double v = self().get(name, fallback);
    if (!(v >= 0.0 && v <= 1.0))
      self().fail(name, "must be in [0, 1] s (a tf wait blocks the callback queue), got " + std::to_string(v));
    return v;
  }
  /// An integer within [min, max] (a queue size, a stride, a cell budget).
  int intInRange(const std::string& name, int fallback, int min, int max) const {
    const int v = self().get(name, fallback);
    if (v < min || v > max)
      self().fail(name, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + std::to_string(v));
    return v;
  }

  using NamedTopic = wheelchair_nav::NamedTopic;
  /// A list of "name:topic" entries (e.g. the evaluator's estimates), or "name:topic[:frame]"
  /// with `with_frame`; every field present must be non-empty, else it fails naming `param`.
  std::vector<NamedTopic> namedTopics(const std::string& param, const std::vector<std::string>& fallback,
                                      bool with_frame = false) const {
    const std::vector<std::string> specs = self().get(param, fallback);
    std::vector<NamedTopic> out;
    for (const std::string& spec : specs) {
      std::vector<std::string> fields(1);
      for (char ch : spec) {
        if (ch == ':') fields.emplace_back();
        else fields.back().push_back(ch);
      }
      const bool sizes_ok = fields.size() == 2 || (with_frame && fields.size() == 3);
      bool empty_field = false;
      for (const std::string& f : fields) empty_field = empty_field || f.empty();
      if (!sizes_ok || empty_field)
        self().fail(param, std::string("entries must be 'name:topic") + (with_frame ? "[:frame]" : "") + "', got '" + spec + "'");
      out.push_back({fields[0], fields[1], fields.size() == 3 ? fields[2] : std::string()});
    }
    return out;
  }

  /// Fails unless the named frames are non-empty and pairwise different (REP-105 needs
  /// distinct frames).
  void requireUniqueFrames(const std::vector<std::pair<std::string, std::string>>& named_frames) const {
    const auto [name, why] = frameConflict(named_frames);
    if (!name.empty()) self().fail(name, why);
  }
  /// Reads each (name, frame) with nonEmpty(), its value the fallback, in order, then
  /// requireUniqueFrames() on them.
  void uniqueFrames(std::initializer_list<std::pair<const char*, std::string&>> frames) const {
    std::vector<std::pair<std::string, std::string>> named_frames;
    for (const auto& [name, frame] : frames) {
      frame = nonEmpty(name, frame);
      named_frames.emplace_back(name, frame);
    }
    requireUniqueFrames(named_frames);
  }
  /// Reads two names that must be non-empty and different (a chair's left and right wheel
  /// joints), each value the fallback; a clash fails naming `second`.
  void differentNames(const std::string& first, std::string& first_value, const std::string& second,
                      std::string& second_value) const {
    first_value = nonEmpty(first, first_value);
    second_value = nonEmpty(second, second_value);
    if (first_value == second_value)
      self().fail(second, "must differ from " + first + " (both '" + first_value + "')");
  }

  /// A core validate() result, "key: why", as the failure naming that parameter.
  void failOnProblem(const std::string& problem) const {
    if (problem.empty()) return;
    const size_t colon = problem.find(": ");
    self().fail(problem.substr(0, colon), colon == std::string::npos ? problem : problem.substr(colon + 2));
  }

 private:
  const Reader& self() const { return static_cast<const Reader&>(*this); }
};

}  // namespace wheelchair_nav
