#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <unistd.h>

#include "wheelchair_nav/common/same_named_members.hpp"
#include "wheelchair_nav/common/yaml_param_reader.hpp"

namespace wheelchair_nav {
namespace {

struct Example {
  int count = 3;
  double gain = 0.5;
  bool enabled = false;
  std::string name = "default";
};

std::string writeParams(const std::string& text) {
  const std::string path = "/tmp/test_same_named_members_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(SameNamedMembers, EachMemberReadsItsOwnKeyAndKeepsItsDefaultWithoutOne) {
  const YamlParamReader p(writeParams("count: 7\nenabled: true\nname: chair\nother_gain: 9.0\n"));
  Example e;
  WHEELCHAIR_NAV_READ_SAME_NAMED(p, e, count, gain, enabled, name);
  EXPECT_EQ(e.count, 7);
  EXPECT_DOUBLE_EQ(e.gain, 0.5);  // no key "gain": the default, not another member's key
  EXPECT_TRUE(e.enabled);
  EXPECT_EQ(e.name, "chair");
}

TEST(SameNamedMembers, APrefixIsPutBeforeEveryKey) {
  const YamlParamReader p(writeParams("other_gain: 9.0\nother_count: 4\ncount: 8\n"));
  Example e;
  WHEELCHAIR_NAV_READ_PREFIXED(p, "other_", e, count, gain);
  EXPECT_EQ(e.count, 4);
  EXPECT_DOUBLE_EQ(e.gain, 9.0);
}

TEST(SameNamedMembers, AValueOfTheWrongTypeFailsNamingItsKey) {
  const YamlParamReader p(writeParams("count: many\n"));
  Example e;
  try {
    WHEELCHAIR_NAV_READ_SAME_NAMED(p, e, gain, count);
    FAIL() << "a string read as an int";
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("'count'"), std::string::npos) << ex.what();
  }
}

TEST(SameNamedMembers, CopiesEachListedMemberAndNoOther) {
  Example from, to;
  from.count = 11;
  from.gain = 2.5;
  from.name = "copied";
  WHEELCHAIR_NAV_COPY_SAME_NAMED(from, to, count, gain);
  EXPECT_EQ(to.count, 11);
  EXPECT_DOUBLE_EQ(to.gain, 2.5);
  EXPECT_EQ(to.name, "default");
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
