#include "wheelchair_nav/ros/common/package_directory.hpp"

#include <ros/package.h>

#include <cstdlib>
#include <iostream>
#include <stdexcept>

namespace wheelchair_nav {

std::string packageDirectory() {
  const std::string directory = ros::package::getPath("wheelchair_nav");
  if (directory.empty()) {
    const char* path = std::getenv("ROS_PACKAGE_PATH");
    throw std::runtime_error(std::string("package 'wheelchair_nav' not found on ROS_PACKAGE_PATH ('") +
                             (path ? path : "") + "'): source the devel/ or install/ setup.bash of its workspace");
  }
  return directory;
}

std::string packageDirectoryOrExit(const std::string& program) {
  try {
    return packageDirectory();
  } catch (const std::runtime_error& e) {
    std::cerr << program << ": " << e.what() << "\n";
    std::exit(1);
  }
}

}  // namespace wheelchair_nav
