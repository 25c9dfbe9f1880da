#pragma once
// Start-up parameter reading for the nodelets: every value is read once in onInit into a
// config struct, and a bad one stops the nodelet with a fatal error that names it.
#include <ros/ros.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "wheelchair_nav/common/param_checks.hpp"
#include "wheelchair_nav/ros/common/typed_param.hpp"

namespace wheelchair_nav {

/// Thrown from onInit when a parameter is absurd; the message names the parameter.
struct ParameterError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// get<T>() from the private node handle; the checked reads (positive, intInRange, ...) are
/// ParamChecks', shared with YamlParamReader.
class ParamReader : public ParamChecks<ParamReader> {
 public:
  explicit ParamReader(const ros::NodeHandle& private_nh) : nh_(private_nh) {}

  /// The parameter, or `fallback` when it is not set. A value of another type is a
  /// ParameterError naming both types (typed_param.hpp: an int is a double, nothing else
  /// converts), as YamlParamReader throws: never the default in silence.
  template <typename T>
  T get(const std::string& name, const T& fallback) const {
    XmlRpc::XmlRpcValue value;
    if (!nh_.getParam(name, value)) return fallback;
    if (std::optional<T> typed = typed_param::as<T>(value)) return *typed;
    fail(name, typed_param::mismatch<T>(value));
  }
  bool has(const std::string& name) const { return nh_.hasParam(name); }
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
