#pragma once
// Where the package's own data (config/, worlds/) is at run time: found through
// ROS_PACKAGE_PATH like $(find wheelchair_nav), so the defaults work from a devel space, an
// install space or a binary package alike (a compile-time source path works only in the first).
#include <string>

namespace wheelchair_nav {

/// The wheelchair_nav package directory (the source tree, or <prefix>/share/wheelchair_nav).
/// Throws std::runtime_error, saying how to fix it, when ROS_PACKAGE_PATH does not lead to it.
std::string packageDirectory();

/// packageDirectory() for a command-line tool: on failure prints "<program>: <why>" to stderr
/// and exits with status 1.
std::string packageDirectoryOrExit(const std::string& program);

}  // namespace wheelchair_nav
