#include "wheelchair_nav/common/yaml_map_reader.hpp"

#include <cmath>
#include <stdexcept>

namespace wheelchair_nav {

namespace {

template <typename Load>
YAML::Node loadOrThrow(const Load& load, const std::string& error_prefix) {
  try {
    return load();
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(error_prefix + e.what());
  }
}

}  // namespace

YAML::Node parseYaml(const std::string& text, const std::string& error_prefix) {
  return loadOrThrow([&text] { return YAML::Load(text); }, error_prefix);
}

YAML::Node parseYamlFile(const std::string& path, const std::string& error_prefix) {
  return loadOrThrow([&path] { return YAML::LoadFile(path); }, error_prefix);
}

YamlMapReader::YamlMapReader(const YAML::Node& root, std::string what, std::string source)
    : root_(root), what_(std::move(what)), source_(std::move(source)) {
  if (!root_.IsMap()) fail("", "the file must be a YAML map");
}

void YamlMapReader::fail(const std::string& key, const std::string& why) const {
  throw std::runtime_error(errorPrefix() + "key '" + key + "': " + why);
}

YAML::Node YamlMapReader::entry(const YAML::Node& map, const std::string& key, const std::string& prefix) {
  if (prefix.empty()) known_.insert(key);
  return map[key];
}

double YamlMapReader::number(const YAML::Node& node, const std::string& key, const std::string& not_a_number) const {
  double v = 0.0;
  if (!node.IsScalar()) fail(key, not_a_number);
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, not_a_number);
  }
  if (!std::isfinite(v)) fail(key, "must be finite");
  return v;
}

Eigen::Vector3d YamlMapReader::vector3(const YAML::Node& node, const std::string& key,
                                       const std::string& element_not_a_number) const {
  if (!node.IsSequence() || node.size() != 3) fail(key, "expected a list of 3 numbers");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = number(node[i], key, element_not_a_number);
  return v;
}

void YamlMapReader::readRequiredNumbers(const YAML::Node& map, const std::string& prefix,
                                        const std::vector<YamlNumber>& numbers) {
  for (const YamlNumber& n : numbers) {
    const YAML::Node node = entry(map, n.key, prefix);
    if (!present(node)) fail(prefix + n.key, "missing");
    *n.value = number(node, prefix + n.key);
  }
}

void YamlMapReader::readOptionalNumbers(const YAML::Node& map, const std::string& prefix,
                                        const std::vector<YamlNumber>& numbers) {
  for (const YamlNumber& n : numbers) {
    const YAML::Node node = entry(map, n.key, prefix);
    if (present(node)) *n.value = number(node, prefix + n.key);
  }
}

std::set<std::string> YamlMapReader::keysOf(const std::vector<YamlNumber>& numbers) {
  std::set<std::string> keys;
  for (const YamlNumber& n : numbers) keys.insert(n.key);
  return keys;
}

void YamlMapReader::rejectUnknownKeys(const YAML::Node& map, const std::string& prefix,
                                      const std::set<std::string>& allowed) const {
  for (const auto& item : map) {
    const std::string key = item.first.as<std::string>();
    if (!allowed.count(key)) fail(prefix + key, "unknown key");
  }
}

}  // namespace wheelchair_nav
