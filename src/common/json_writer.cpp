#include "wheelchair_nav/common/json_writer.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "wheelchair_nav/common/atomic_file.hpp"

namespace wheelchair_nav {

namespace {

std::string formatted(const char* format, int digits, double value) {
  if (!std::isfinite(value)) return "null";
  char buffer[384];  // %.*f of the largest double with a few decimals fits
  std::snprintf(buffer, sizeof buffer, format, digits, value);
  return buffer;
}

}  // namespace

std::string jsonQuoted(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': quoted += "\\\""; break;
      case '\\': quoted += "\\\\"; break;
      case '\n': quoted += "\\n"; break;
      case '\t': quoted += "\\t"; break;
      case '\r': quoted += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
          quoted += escaped;
        } else {
          quoted += c;
        }
    }
  }
  return quoted + "\"";
}

JsonValue::JsonValue(const char* text) : text_(jsonQuoted(text)) {}
JsonValue::JsonValue(const std::string& text) : text_(jsonQuoted(text)) {}
JsonValue::JsonValue(const JsonObject& object) : text_(object.str()) {}

JsonValue JsonValue::fixed(double value, int decimals) { return {Raw{}, formatted("%.*f", decimals, value)}; }

JsonValue JsonValue::number(double value, int significant_digits) {
  return {Raw{}, formatted("%.*g", significant_digits, value)};
}

JsonValue JsonValue::null() { return {Raw{}, "null"}; }

JsonValue JsonValue::array(const std::vector<JsonValue>& items) {
  std::string text = "[";
  for (size_t i = 0; i < items.size(); ++i) text += (i ? ", " : "") + items[i].text();
  return {Raw{}, text + "]"};
}

JsonObject& JsonObject::add(const std::string& key, const JsonValue& value) {
  members_.emplace_back(jsonQuoted(key), value.text());
  return *this;
}

std::string JsonObject::str() const {
  std::string text = "{";
  for (size_t i = 0; i < members_.size(); ++i)
    text += (i ? ", " : "") + members_[i].first + ": " + members_[i].second;
  return text + "}";
}

std::string JsonObject::multiLine() const {
  std::string text = "{";
  for (size_t i = 0; i < members_.size(); ++i)
    text += (i ? ",\n  " : "\n  ") + members_[i].first + ": " + members_[i].second;
  return text + "\n}";
}

void writeJsonFile(const std::string& path, const JsonObject& object, bool multi_line) {
  try {
    writeFileAtomically(path, (multi_line ? object.multiLine() : object.str()) + "\n");
  } catch (const FileSaveError& e) {
    throw std::runtime_error("cannot write " + printablePath(path) + ": " + e.reason());
  }
}

bool writeJsonFileOrReport(const std::string& program, const std::string& path, const JsonObject& object,
                           bool multi_line) {
  try {
    writeJsonFile(path, object, multi_line);
    return true;
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return false;
  }
}

}  // namespace wheelchair_nav
