#pragma once
// The one way a component refuses a bad configuration: its config's validate() ("" when valid,
// else "name: why") becomes std::invalid_argument("<owner>: name: why").
#include <stdexcept>
#include <string>

namespace wheelchair_nav {

/// `config` itself when config.validate() finds nothing; throws std::invalid_argument, the
/// message prefixed by `owner`, otherwise. For member initialisers: config_(validated(c, "X")).
template <typename Config>
const Config& validated(const Config& config, const std::string& owner) {
  const std::string why = config.validate();
  if (!why.empty()) throw std::invalid_argument(owner + ": " + why);
  return config;
}

}  // namespace wheelchair_nav
