// The checked reads shared by the chair profile's and the platform's readers: every error names
// the kind of file, the file and the key (prefixed for a nested map), and a key no read asked
// for is refused.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "wheelchair_nav/common/yaml_map_reader.hpp"

namespace wheelchair_nav {
namespace {

/// A reader of `gain` (required), `offset` (optional), `axis` (a vector) and the map `limits`.
class GainFileReader : YamlMapReader {
 public:
  explicit GainFileReader(const std::string& text) : YamlMapReader(parseYaml(text, "gain file: "), "gain file", "g.yaml") {}

  double gain = 0.0;
  double offset = 7.0;
  double low = 0.0, high = 0.0;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();

  void read() {
    readRequiredNumbers(root(), "", {{"gain", &gain}});
    readOptionalNumbers(root(), "", {{"offset", &offset}});
    const YAML::Node a = entry(root(), "axis", "");
    if (present(a)) axis = vector3(a, "axis", "expected a number");
    const YAML::Node limits = entry(root(), "limits", "");
    if (present(limits)) {
      const std::vector<YamlNumber> bounds = {{"low", &low}, {"high", &high}};
      readRequiredNumbers(limits, "limits.", bounds);
      rejectUnknownKeys(limits, "limits.", keysOf(bounds));
    }
    rejectUnknownTopLevelKeys();
  }
};

std::string errorOf(const std::string& text) {
  try {
    GainFileReader(text).read();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "accepted";
}

TEST(YamlMapReader, ReadsRequiredOptionalNestedAndVectors) {
  GainFileReader r("gain: 2.5\naxis: [0, 0, 1]\nlimits: {low: -1, high: 3}\n");
  r.read();
  EXPECT_DOUBLE_EQ(r.gain, 2.5);
  EXPECT_DOUBLE_EQ(r.offset, 7.0);  // absent: kept
  EXPECT_EQ(r.axis, Eigen::Vector3d(0, 0, 1));
  EXPECT_DOUBLE_EQ(r.low, -1.0);
  EXPECT_DOUBLE_EQ(r.high, 3.0);
  GainFileReader with_null("gain: 1\noffset: ~\n");
  with_null.read();
  EXPECT_DOUBLE_EQ(with_null.offset, 7.0);  // null: as absent
}

TEST(YamlMapReader, ErrorsNameTheFileAndTheKey) {
  const std::string start = "gain file 'g.yaml': key ";
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"offset: 1\n", "'gain': missing"},
      {"gain: ~\n", "'gain': missing"},
      {"gain: abc\n", "'gain': expected a number"},
      {"gain: [1]\n", "'gain': expected a number"},
      {"gain: .inf\n", "'gain': must be finite"},
      {"gain: 1\noffset: x\n", "'offset': expected a number"},
      {"gain: 1\naxis: [1, 2]\n", "'axis': expected a list of 3 numbers"},
      {"gain: 1\naxis: [1, 2, z]\n", "'axis': expected a number"},
      {"gain: 1\nlimits: {low: 1}\n", "'limits.high': missing"},
      {"gain: 1\nlimits: {low: 1, high: 2, wide: 3}\n", "'limits.wide': unknown key"},
      {"gain: 1\ngian: 2\n", "'gian': unknown key"},
      {"[1, 2]\n", "'': the file must be a YAML map"},
  };
  for (const auto& [yaml, error] : refused) EXPECT_EQ(errorOf(yaml), start + error) << yaml;
}

TEST(YamlMapReader, YamlErrorsKeepTheCallersPrefix) {
  try {
    parseYaml("a: [", "x.yaml: not YAML: ");
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("x.yaml: not YAML: ", 0), 0u) << e.what();
    EXPECT_GT(std::string(e.what()).size(), std::string("x.yaml: not YAML: ").size());
  }
  EXPECT_THROW(parseYamlFile("/nonexistent/x.yaml", "x: "), std::runtime_error);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
