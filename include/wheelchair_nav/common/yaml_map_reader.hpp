#pragma once
// The checked reads of a YAML file that is one map of named values (a chair profile, a
// simulator platform): every error names the file and the key, "<what> '<source>': key
// '<key>': <why>", and a key the reader never asked for is refused. The readers of those
// files derive from it and say which keys are required and what each value must be.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <set>
#include <string>
#include <vector>

namespace wheelchair_nav {

/// YAML::Load(text); a YAML error throws std::runtime_error(error_prefix + yaml-cpp's message).
YAML::Node parseYaml(const std::string& text, const std::string& error_prefix);
/// YAML::LoadFile(path), with the errors of parseYaml().
YAML::Node parseYamlFile(const std::string& path, const std::string& error_prefix);

/// A number of a map and the variable it is read into.
struct YamlNumber {
  const char* key;
  double* value;
};

class YamlMapReader {
 protected:
  /// `what` names the kind of file ("chair profile", "platform"), `source` the file. Fails
  /// unless `root` is a map.
  YamlMapReader(const YAML::Node& root, std::string what, std::string source);

  /// "<what> '<source>': ", how every error starts.
  std::string errorPrefix() const { return what_ + " '" + source_ + "': "; }
  [[noreturn]] void fail(const std::string& key, const std::string& why) const;

  const YAML::Node& root() const { return root_; }
  /// map[key]; a key of the file's top level (`prefix` empty) counts as known.
  YAML::Node entry(const YAML::Node& map, const std::string& key, const std::string& prefix);
  static bool present(const YAML::Node& node) { return node.IsDefined() && !node.IsNull(); }

  /// `node` as a finite number, else fail(key, not_a_number) or fail(key, "must be finite").
  double number(const YAML::Node& node, const std::string& key,
                const std::string& not_a_number = "expected a number") const;
  /// `node` as a list of 3 finite numbers (else "expected a list of 3 numbers"); an element
  /// that is not a number fails with `element_not_a_number`.
  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& key,
                          const std::string& element_not_a_number) const;
  /// Each of `numbers` from `map`, in order: "missing" when absent or null.
  void readRequiredNumbers(const YAML::Node& map, const std::string& prefix, const std::vector<YamlNumber>& numbers);
  /// Each of `numbers` that `map` has, in order; the others keep their values.
  void readOptionalNumbers(const YAML::Node& map, const std::string& prefix, const std::vector<YamlNumber>& numbers);
  static std::set<std::string> keysOf(const std::vector<YamlNumber>& numbers);

  /// Fails with "unknown key" for the first key of `map` not in `allowed` (named prefix + key).
  void rejectUnknownKeys(const YAML::Node& map, const std::string& prefix, const std::set<std::string>& allowed) const;
  /// The same for the top level, where the keys read through entry() are the known ones.
  void rejectUnknownTopLevelKeys() const { rejectUnknownKeys(root_, "", known_); }

 private:
  YAML::Node root_;
  std::string what_;
  std::string source_;
  std::set<std::string> known_;
};

}  // namespace wheelchair_nav
