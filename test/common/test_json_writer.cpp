#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <unistd.h>

#include "wheelchair_nav/common/json_writer.hpp"

namespace wheelchair_nav {
namespace {

TEST(JsonWriter, KeepsTheOrderAndFormatsEachNumberAsAsked) {
  JsonObject nested;
  nested.add("ms_p50", JsonValue::fixed(1.23456, 3)).add("count", 7);
  JsonObject o;
  o.add("frames", 150)
      .add("ok", true)
      .add("name", "icp")
      .add("ratio", JsonValue::number(0.123456789))
      .add("precise", JsonValue::number(1.123456789, 8))
      .add("stats", nested)
      .add("points", JsonValue::array({JsonValue::fixed(1.0, 6), JsonValue::number(2.5)}));
  EXPECT_EQ(o.str(),
            "{\"frames\": 150, \"ok\": true, \"name\": \"icp\", \"ratio\": 0.123457, \"precise\": 1.1234568, "
            "\"stats\": {\"ms_p50\": 1.235, \"count\": 7}, \"points\": [1.000000, 2.5]}");
}

TEST(JsonWriter, NumbersAsTheStreamsAndPrintfPrintedThem) {
  std::ostringstream stream;
  stream << 1234567.0 << " " << 0.0001234 << " " << 15.0;
  EXPECT_EQ(JsonValue::number(1234567.0).text() + " " + JsonValue::number(0.0001234).text() + " " +
                JsonValue::number(15.0).text(),
            stream.str());
  EXPECT_EQ(JsonValue::fixed(2.0 / 3.0, 6).text(), std::to_string(2.0 / 3.0));
  EXPECT_EQ(JsonValue::fixed(12.5, 0).text(), "12");  // printf's round-half-even on the binary value
  EXPECT_EQ(JsonValue(static_cast<size_t>(42)).text(), "42");
  EXPECT_EQ(JsonValue(-3L).text(), "-3");
}

TEST(JsonWriter, NonFiniteNumbersAreNull) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(JsonValue::fixed(nan, 3).text(), "null");
  EXPECT_EQ(JsonValue::number(-inf).text(), "null");
  EXPECT_EQ(JsonValue::null().text(), "null");
}

TEST(JsonWriter, QuotesStrings) {
  EXPECT_EQ(jsonQuoted("a \"b\"\\c\nd\x01"), "\"a \\\"b\\\"\\\\c\\nd\\u0001\"");
}

TEST(JsonWriter, MultiLinePutsEachMemberOnItsLine) {
  JsonObject inner;
  inner.add("a", 1);
  JsonObject o;
  o.add("frames", 3).add("icp", inner);
  EXPECT_EQ(o.multiLine(), "{\n  \"frames\": 3,\n  \"icp\": {\"a\": 1}\n}");
  EXPECT_EQ(JsonObject().str(), "{}");
}

TEST(JsonWriter, WritesTheFileOrSaysItCannot) {
  char directory[] = "/tmp/test_json_writer_XXXXXX";
  ASSERT_NE(mkdtemp(directory), nullptr);
  const std::string path = std::string(directory) + "/out.json";
  JsonObject o;
  o.add("frames", 3);
  writeJsonFile(path, o);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "{\"frames\": 3}\n");
  std::remove(path.c_str());
  rmdir(directory);
  try {
    writeJsonFile(std::string(directory) + "/missing/out.json", o);
    FAIL() << "no error for an unwritable path";
  } catch (const std::runtime_error& e) {
    // The path and why (atomic_file's reason, with the system's text).
    EXPECT_EQ(std::string(e.what()), "cannot write " + std::string(directory) + "/missing/out.json: its directory '" +
                                         std::string(directory) + "/missing' cannot be used: No such file or directory");
  }
}

TEST(JsonWriter, AToolReportsWhatItCannotWrite) {
  JsonObject o;
  o.add("frames", 3);
  testing::internal::CaptureStderr();
  EXPECT_FALSE(writeJsonFileOrReport("bench_x", "/nonexistent/dir/out.json", o));
  EXPECT_EQ(testing::internal::GetCapturedStderr(),
            "bench_x: cannot write /nonexistent/dir/out.json: its directory '/nonexistent/dir' cannot be used: No such "
            "file or directory\n");
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
