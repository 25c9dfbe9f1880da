#pragma once
// Start-up parameter reading for the nodelets: every value is read once in onInit into a
// config struct, and a bad one stops the nodelet with a fatal error that names it.
#include <ros/ros.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "wheelchair_nav/common/param_checks.hpp"

namespace wheelchair_nav {

/// Thrown from onInit when a parameter is absurd; the message names the parameter.
struct ParameterError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

class ParamReader {
 public:
  explicit ParamReader(const ros::NodeHandle& private_nh) : nh_(private_nh) {}

  template <typename T>
  T get(const std::string& name, const T& fallback) const {
    T value;
    nh_.param<T>(name, value, fallback);
    return value;
  }
  double positive(const std::string& name, double fallback) const { return positiveParam(*this, name, fallback); }
  double nonNegative(const std::string& name, double fallback) const { return nonNegativeParam(*this, name, fallback); }
  std::string nonEmpty(const std::string& name, const std::string& fallback) const {
    return nonEmptyParam(*this, name, fallback);
  }
  /// A list of "name:topic" entries (e.g. the evaluator's estimates), split; a malformed entry
  /// fails naming the parameter.
  struct NamedTopic {
    std::string name, topic;
    std::string frame;  ///< the optional third field (with_frame), else empty
  };
  /// A list of "name:topic" entries, or "name:topic[:frame]" with `with_frame`; every field
  /// present must be non-empty.
  std::vector<NamedTopic> namedTopics(const std::string& param, const std::vector<std::string>& fallback,
                                      bool with_frame = false) const {
    std::vector<std::string> specs;
    nh_.param<std::vector<std::string>>(param, specs, fallback);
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
        fail(param, std::string("entries must be 'name:topic") + (with_frame ? "[:frame]" : "") + "', got '" + spec + "'");
      out.push_back({fields[0], fields[1], fields.size() == 3 ? fields[2] : std::string()});
    }
    return out;
  }
  /// Throws unless the named frames are pairwise different (REP-105 needs distinct frames).
  static void requireUniqueFrames(const NamedFrames& named_frames) {
    const auto [name, why] = frameClash(named_frames);
    if (!name.empty()) throw ParameterError("parameter '" + name + "' " + why);
  }
  /// Throws a ParameterError naming the parameter in this node's namespace.
  [[noreturn]] void fail(const std::string& name, const std::string& why) const {
    throw ParameterError("parameter '" + nh_.resolveName(name) + "' " + why);
  }
  /// For validate() results of the core configs: empty string means valid.
  void require(const std::string& problem) const {
    if (!problem.empty()) throw ParameterError("parameter " + problem + " (in " + nh_.getNamespace() + ")");
  }
  const ros::NodeHandle& handle() const { return nh_; }

 private:
  ros::NodeHandle nh_;
};

/// onInit's start-up step: `read` fills a config from the private parameters; an absurd one
/// is logged as fatal, naming the parameter, and stops the nodelet from loading.
template <typename ReadConfig>
auto readConfigOrFail(const ros::NodeHandle& private_nh, const std::string& who, ReadConfig read) {
  try {
    return read(ParamReader(private_nh));
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", who.c_str(), e.what());
    throw;
  }
}

}  // namespace wheelchair_nav
