#include "wheelchair_nav/common/command_line.hpp"

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <utility>

namespace wheelchair_nav {

CommandLine::CommandLine(std::string program, std::string usage)
    : program_(std::move(program)), usage_(std::move(usage)) {}

CommandLine& CommandLine::option(const std::string& name, ValueHandler handler) {
  options_[name] = std::move(handler);
  return *this;
}

CommandLine& CommandLine::option(const std::string& name, std::string& target) {
  return option(name, [&target](const std::string& value) { target = value; });
}

CommandLine& CommandLine::flag(const std::string& name, bool& target) {
  flags_[name] = &target;
  return *this;
}

CommandLine& CommandLine::positional(ValueHandler handler) {
  positional_ = std::move(handler);
  return *this;
}

bool CommandLine::parse(const std::vector<std::string>& arguments) const {
  for (size_t i = 0; i < arguments.size(); ++i) {
    const std::string& arg = arguments[i];
    if (arg == "--help" || arg == "-h") return false;
    const auto flag = flags_.find(arg);
    if (flag != flags_.end()) {
      *flag->second = true;
      continue;
    }
    if (positional_ && arg.rfind("--", 0) != 0) {
      positional_(arg);
      continue;
    }
    if (i + 1 >= arguments.size()) throw UsageError("missing value after " + arg);
    const std::string& value = arguments[++i];
    const auto option = options_.find(arg);
    if (option == options_.end()) throw UsageError("unknown option " + arg);
    option->second(value);
  }
  return true;
}

void CommandLine::parseOrExit(int argc, char** argv) const {
  try {
    if (!parse(std::vector<std::string>(argv + 1, argv + argc))) exitWithUsage(nullptr);
  } catch (const UsageError& e) {
    exitWithUsage(e.what());
  }
}

void CommandLine::exitWithUsage(const char* message) const {
  if (message) std::cerr << program_ << ": " << message << "\n";
  std::cerr << usage_;
  std::exit(message ? 2 : 0);
}

std::optional<long> parseLong(const std::string& text) {
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (*end != '\0') return std::nullopt;
  return value;
}

std::optional<unsigned long long> parseUnsigned(const std::string& text) {
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  if (*end != '\0') return std::nullopt;
  return value;
}

std::optional<double> parseDouble(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (*end != '\0') return std::nullopt;
  return value;
}

double numberInRange(const std::string& option, const std::string& value, double lo, double hi) {
  const std::optional<double> x = parseDouble(value);
  if (!x || !(*x >= lo && *x <= hi))
    throw UsageError(option + " needs a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return *x;
}

std::vector<std::string> splitList(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, separator);) parts.push_back(part);
  return parts;
}

}  // namespace wheelchair_nav
