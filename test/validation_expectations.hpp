#pragma once
// Whether a config's validate() names the parameter it refuses, for the gtests: the message
// ("key: why") is what a user reads in the node's fatal, so it must say what to fix.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace wheelchair_nav {
namespace test {

/// One way to spoil a valid config, and the parameter validate() must then name.
template <typename Config>
struct Spoiled {
  std::string key;
  std::function<void(Config&)> spoil;
};

/// A copy of `config` changed by `edit`.
template <typename Config, typename Edit>
Config edited(Config config, Edit&& edit) {
  edit(config);
  return config;
}

/// Where validate()'s message must name the key: first ("key: why", the usual form) or anywhere.
enum class KeyAt { kStart, kAnywhere };

/// Expects validate() of each spoiled copy of `valid` to name the spoiled key, at `where`.
template <typename Config>
void expectProblemsName(const Config& valid, KeyAt where, const std::vector<Spoiled<Config>>& cases) {
  for (const Spoiled<Config>& c : cases) {
    const std::string problem = edited(valid, c.spoil).validate();
    const bool named = where == KeyAt::kStart ? problem.rfind(c.key, 0) == 0 : problem.find(c.key) != std::string::npos;
    EXPECT_TRUE(named) << "spoiled " << c.key << ", validate() says \"" << problem << "\"";
  }
}

/// Expects read() to refuse `input` (std::invalid_argument) with a message naming
/// "parameter '<parameter>'", as the YAML and ROS parameter readers' fatal errors do.
template <typename Read>
void expectReadRefusesNaming(Read&& read, const std::string& input, const std::string& parameter) {
  try {
    read(input);
    ADD_FAILURE() << "accepted: " << input;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("parameter '" + parameter + "'"), std::string::npos) << e.what();
  }
}

}  // namespace test
}  // namespace wheelchair_nav
