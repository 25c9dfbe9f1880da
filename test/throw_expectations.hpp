#pragma once
// Whether a call throws an error whose message says what went wrong, for the gtests: the message
// is what a user reads (a node's fatal, a tool's error), so it must name the file, key or value.
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace wheelchair_nav {
namespace test {

/// Succeeds when `call()` throws an `Exception` whose what() contains each of `parts`; the
/// failure quotes the message and the missing part, or says that nothing was thrown. Another
/// exception type propagates, and gtest fails the test on it.
template <typename Exception, typename Call>
::testing::AssertionResult throwsMentioning(Call&& call, const std::vector<std::string>& parts) {
  try {
    call();
  } catch (const Exception& e) {
    const std::string what = e.what();
    for (const std::string& part : parts) {
      if (what.find(part) == std::string::npos)
        return ::testing::AssertionFailure() << "the message \"" << what << "\" lacks \"" << part << "\"";
    }
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "nothing was thrown";
}

}  // namespace test
}  // namespace wheelchair_nav
