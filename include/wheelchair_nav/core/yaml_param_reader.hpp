#pragma once
// Reads a flat ROS-parameter YAML file (key: value) with the interface of ParamReader, so the
// offline tools load the very files the nodelets get through rosparam.
#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

namespace wheelchair_nav {

class YamlParamReader {
 public:
  /// Throws std::runtime_error naming the file when it cannot be read or is not a map.
  explicit YamlParamReader(const std::string& path) : path_(path) {
    try {
      root_ = YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
      throw std::runtime_error(path + ": " + e.what());
    }
    if (!root_.IsMap()) throw std::runtime_error(path + ": expected a map of parameters");
  }

  template <typename T>
  T get(const std::string& name, const T& fallback) const {
    const YAML::Node node = root_[name];
    if (!node) return fallback;
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(name, "has the wrong type");
    }
  }

  [[noreturn]] void fail(const std::string& name, const std::string& why) const {
    throw std::invalid_argument("parameter '" + name + "' " + why + " (in " + path_ + ")");
  }

  void require(const std::string& problem) const {
    if (!problem.empty()) throw std::invalid_argument("parameter " + problem + " (in " + path_ + ")");
  }

 private:
  std::string path_;
  YAML::Node root_;
};

}  // namespace wheelchair_nav
