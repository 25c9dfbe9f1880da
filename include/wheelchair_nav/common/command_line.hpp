#pragma once
// The command-line tools' option parser: `--name VALUE` options, `--name` flags and positional
// arguments, with the tools' common conventions: --help or -h prints the usage to stderr and
// exits 0; a bad command line prints "<program>: <why>" and the usage and exits 2.
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace wheelchair_nav {

/// A bad command line; the message is what follows "<program>: ".
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Values as the tools parse them: the whole text must be the number (C library conversion,
// base 10); std::nullopt otherwise.
std::optional<long> parseLong(const std::string& text);
std::optional<unsigned long long> parseUnsigned(const std::string& text);
std::optional<double> parseDouble(const std::string& text);

/// A number in [lo, hi]; otherwise UsageError "<option> needs a number in [lo, hi]" (the
/// bounds as std::to_string prints them).
double numberInRange(const std::string& option, const std::string& value, double lo, double hi);

/// `text` split at every `separator` ("a,b" -> {"a", "b"}; a trailing separator adds nothing).
std::vector<std::string> splitList(const std::string& text, char separator);

class CommandLine {
 public:
  using ValueHandler = std::function<void(const std::string& value)>;

  /// `usage`: the full usage text (its lines end with '\n').
  CommandLine(std::string program, std::string usage);

  /// `--name VALUE`: the next argument, whatever it is, goes to `handler`, which throws
  /// UsageError for a bad value.
  CommandLine& option(const std::string& name, ValueHandler handler);
  /// `--name VALUE` stored as given.
  CommandLine& option(const std::string& name, std::string& target);
  /// `--name X` with X a number in [lo, hi] (numberInRange), converted to the target's type
  /// (truncated for an integer; for a bool, X != 0).
  template <typename Number>
  CommandLine& number(const std::string& name, double lo, double hi, Number& target) {
    return option(name, [name, lo, hi, &target](const std::string& value) {
      target = static_cast<Number>(numberInRange(name, value, lo, hi));
    });
  }
  /// `--name` without a value: sets `target`.
  CommandLine& flag(const std::string& name, bool& target);
  /// Arguments not starting with "--" (without a handler they are options missing a value or
  /// unknown, as any other).
  CommandLine& positional(ValueHandler handler);

  /// Parses the arguments (without the program name). Returns false when help was asked for;
  /// throws UsageError for a bad command line.
  bool parse(const std::vector<std::string>& arguments) const;
  /// parse() on main's arguments, exiting as the header says on help or an error.
  void parseOrExit(int argc, char** argv) const;

  /// Prints "<program>: <message>" (when not null) and the usage to stderr, then exits:
  /// with 2 after a message, 0 without (help).
  [[noreturn]] void exitWithUsage(const char* message) const;
  [[noreturn]] void fail(const std::string& message) const { exitWithUsage(message.c_str()); }

  const std::string& program() const { return program_; }

 private:
  std::string program_;
  std::string usage_;
  std::map<std::string, ValueHandler> options_;
  std::map<std::string, bool*> flags_;
  ValueHandler positional_;
};

}  // namespace wheelchair_nav
