#pragma once
// Reads flat ROS-parameter YAML files (key: value) with the interface of ParamReader, so the
// offline tools load the very files the nodelets get through rosparam: like a launch file's
// successive <rosparam load>, a later file's key overrides an earlier one's. The checked reads
// (positive, intInRange, ...) are ParamChecks', shared with ParamReader.
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "wheelchair_nav/common/param_checks.hpp"
#include "wheelchair_nav/common/yaml_map_reader.hpp"

namespace wheelchair_nav {

class YamlParamReader : public ParamChecks<YamlParamReader> {
 public:
  /// Throws std::runtime_error naming the file when one cannot be read or is not a map.
  /// Empty paths are skipped.
  explicit YamlParamReader(const std::vector<std::string>& paths) {
    for (const std::string& path : paths) {
      if (path.empty()) continue;
      const YAML::Node root = parseYamlFile(path, path + ": ");
      if (!root.IsMap()) throw std::runtime_error(path + ": expected a map of parameters");
      files_.push_back({path, root});
    }
  }
  explicit YamlParamReader(const std::string& path) : YamlParamReader(std::vector<std::string>{path}) {}

  template <typename T>
  T get(const std::string& name, const T& fallback) const {
    for (auto file = files_.rbegin(); file != files_.rend(); ++file) {
      const YAML::Node node = file->root[name];
      if (!node) continue;
      try {
        return node.as<T>();
      } catch (const YAML::Exception&) {
        throw std::invalid_argument("parameter '" + name + "' has the wrong type (in " + file->path + ")");
      }
    }
    return fallback;
  }

  bool has(const std::string& name) const {
    for (const File& f : files_)
      if (f.root[name]) return true;
    return false;
  }

  [[noreturn]] void fail(const std::string& name, const std::string& why) const {
    throw std::invalid_argument("parameter '" + name + "' " + why + " (in " + paths() + ")");
  }

  void require(const std::string& problem) const {
    if (!problem.empty()) throw std::invalid_argument("parameter " + problem + " (in " + paths() + ")");
  }

 private:
  struct File {
    std::string path;
    YAML::Node root;
  };
  std::string paths() const {
    std::string out;
    for (const File& f : files_) out += (out.empty() ? "" : " + ") + f.path;
    return out;
  }
  std::vector<File> files_;
};

}  // namespace wheelchair_nav
