#pragma once
// The tools' JSON output: objects whose members keep their order and whose numbers are
// formatted as each figure asks (fixed decimals or significant digits), so that the files the
// scripts read keep their keys and figures. Non-finite numbers are written as null (valid JSON).
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace wheelchair_nav {

class JsonObject;

/// The text of one JSON value.
class JsonValue {
 public:
  JsonValue(bool value) : text_(value ? "true" : "false") {}
  template <typename Integer, typename = std::enable_if_t<std::is_integral_v<Integer> && !std::is_same_v<Integer, bool>>>
  JsonValue(Integer value) : text_(std::to_string(value)) {}
  JsonValue(const char* text);  ///< a string, quoted and escaped
  JsonValue(const std::string& text);
  JsonValue(const JsonObject& object);
  JsonValue(double) = delete;  ///< say how: fixed() or number()

  /// "%.*f" (std::to_string is fixed(value, 6)).
  static JsonValue fixed(double value, int decimals);
  /// As a default std::ostream prints it ("%.*g"; precision 6 unless told).
  static JsonValue number(double value, int significant_digits = 6);
  static JsonValue null();
  static JsonValue array(const std::vector<JsonValue>& items);

  const std::string& text() const { return text_; }

 private:
  struct Raw {};
  JsonValue(Raw, std::string text) : text_(std::move(text)) {}
  std::string text_;
};

class JsonObject {
 public:
  /// Appends a member (keys are not checked for repeats: the caller's order is the file's).
  JsonObject& add(const std::string& key, const JsonValue& value);
  bool empty() const { return members_.empty(); }

  /// {"a": 1, "b": {"c": 2}} on one line.
  std::string str() const;
  /// The members one per line, indented by two spaces (nested objects on their line).
  std::string multiLine() const;

 private:
  std::vector<std::pair<std::string, std::string>> members_;  ///< quoted key, value text
};

/// `text` quoted as a JSON string.
std::string jsonQuoted(const std::string& text);

/// Writes `object` (one line, or multiLine()) and a newline to `path`, atomically
/// (writeFileAtomically: the file saved before stays when it fails); throws
/// std::runtime_error("cannot write <path>: <why>") when it cannot.
void writeJsonFile(const std::string& path, const JsonObject& object, bool multi_line = false);

/// writeJsonFile for a command-line tool: on failure prints "<program>: cannot write <path>:
/// <why>" to stderr and returns false.
bool writeJsonFileOrReport(const std::string& program, const std::string& path, const JsonObject& object,
                           bool multi_line = false);

}  // namespace wheelchair_nav
