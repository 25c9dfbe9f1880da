#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "wheelchair_nav/common/command_line.hpp"

namespace wheelchair_nav {
namespace {

struct Parsed {
  std::string json, bag;
  bool search = false;
  double range = 0.0;
};

CommandLine toolLine(Parsed& p) {
  CommandLine line("tool", "usage: tool [--json F] [--range R] [--search] BAG\n");
  line.option("--json", p.json)
      .option("--range", [&p](const std::string& v) { p.range = numberInRange("--range", v, 0.5, 100.0); })
      .flag("--search", p.search)
      .positional([&p](const std::string& v) { p.bag = v; });
  return line;
}

std::string usageErrorOf(const CommandLine& line, const std::vector<std::string>& args) {
  try {
    line.parse(args);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(CommandLine, StoresOptionsFlagsAndPositionalArguments) {
  Parsed p;
  EXPECT_TRUE(toolLine(p).parse({"run.bag", "--json", "out.json", "--search", "--range", "3.5"}));
  EXPECT_EQ(p.bag, "run.bag");
  EXPECT_EQ(p.json, "out.json");
  EXPECT_TRUE(p.search);
  EXPECT_DOUBLE_EQ(p.range, 3.5);
}

TEST(CommandLine, HelpStopsParsingWherever) {
  Parsed p;
  EXPECT_FALSE(toolLine(p).parse({"--json", "a", "-h", "--json", "b"}));
  EXPECT_EQ(p.json, "a");
  EXPECT_FALSE(toolLine(p).parse({"--help"}));
}

TEST(CommandLine, AValueIsTheNextArgumentWhateverItIs) {
  Parsed p;
  EXPECT_TRUE(toolLine(p).parse({"--json", "--help"}));
  EXPECT_EQ(p.json, "--help");
}

TEST(CommandLine, ReportsMissingValuesUnknownOptionsAndBadNumbers) {
  Parsed p;
  const CommandLine line = toolLine(p);
  EXPECT_EQ(usageErrorOf(line, {"--json"}), "missing value after --json");
  EXPECT_EQ(usageErrorOf(line, {"--frames", "3"}), "unknown option --frames");
  EXPECT_EQ(usageErrorOf(line, {"--range", "0.1"}), "--range needs a number in [0.500000, 100.000000]");
  EXPECT_EQ(usageErrorOf(line, {"--range", "2x"}), "--range needs a number in [0.500000, 100.000000]");
  EXPECT_EQ(usageErrorOf(line, {"--range", "nan"}), "--range needs a number in [0.500000, 100.000000]");
}

TEST(CommandLine, WithoutAPositionalHandlerABareWordIsAnOption) {
  CommandLine line("tool", "usage\n");
  EXPECT_EQ(usageErrorOf(line, {"word"}), "missing value after word");
  EXPECT_EQ(usageErrorOf(line, {"word", "x"}), "unknown option word");
}

TEST(CommandLineValues, WholeTextOrNothing) {
  EXPECT_EQ(parseLong("42"), 42L);
  EXPECT_EQ(parseLong("-7"), -7L);
  EXPECT_FALSE(parseLong("4.2"));
  EXPECT_FALSE(parseLong("12abc"));
  EXPECT_EQ(parseUnsigned("18446744073709551615"), 18446744073709551615ULL);
  EXPECT_FALSE(parseUnsigned("1e3"));
  EXPECT_EQ(parseDouble("1e-3"), 1e-3);
  EXPECT_FALSE(parseDouble("0.5m"));
}

TEST(CommandLineValues, SplitsLists) {
  EXPECT_EQ(splitList("icp,pcl_stock,prior", ','), (std::vector<std::string>{"icp", "pcl_stock", "prior"}));
  EXPECT_EQ(splitList("a,,b", ','), (std::vector<std::string>{"a", "", "b"}));
  EXPECT_EQ(splitList("a,", ','), (std::vector<std::string>{"a"}));
  EXPECT_TRUE(splitList("", ',').empty());
}

TEST(CommandLineDeathTest, ExitsWithTwoAndTheMessageOnAnError) {
  Parsed p;
  const CommandLine line = toolLine(p);
  char program[] = "tool", option[] = "--nope", value[] = "1";
  char* argv[] = {program, option, value};
  EXPECT_EXIT(line.parseOrExit(3, argv), ::testing::ExitedWithCode(2), "tool: unknown option --nope\nusage: tool");
  char help[] = "--help";
  char* help_argv[] = {program, help};
  EXPECT_EXIT(line.parseOrExit(2, help_argv), ::testing::ExitedWithCode(0), "^usage: tool");
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
