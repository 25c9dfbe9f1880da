#!/usr/bin/env bash
# Installs the Debian 12 packages wheelchair_nav needs (ROS 1 from Debian's own archive).
# Idempotent: does nothing when everything is present. Uses sudo when not root.
set -euo pipefail
# Grouped by package.xml key (rosdep key -> the Debian 12 packages that provide it); keep the two
# files in step: a key added to package.xml gets its Debian package(s) here and vice versa.
PKGS=(
  # toolchain and catkin (buildtool_depend catkin; message_generation, message_runtime)
  build-essential cmake pkg-config
  ros-base-dev catkin python3-catkin-pkg python3-rospkg python3-empy
  # buildtool_depend python3-setuptools: setup.py (catkin_python_setup, src/wheelchair_nav)
  python3-setuptools
  ros-message-generation ros-message-runtime
  # <depend>: ROS C++ packages (Debian splits most into lib*-dev and python3-*)
  libroscpp-dev libnodelet-dev libnodeletlib-tools pluginlib-dev
  libtf2-dev libtf2-ros-dev python3-tf2-ros libtf2-eigen-dev libtf2-geometry-msgs-dev
  libgeometry-msgs-dev python3-geometry-msgs libnav-msgs-dev python3-nav-msgs
  libsensor-msgs-dev python3-sensor-msgs libstd-msgs-dev libstd-srvs-dev python3-std-srvs
  libros-rosgraph-msgs-dev libtopic-tools-dev librosbag-dev python3-rosbag
  libtf2-msgs-dev python3-tf2-msgs libvisualization-msgs-dev python3-visualization-msgs
  libmessage-filters-dev
  libdiagnostic-updater-dev libdiagnostic-msgs-dev
  libdynamic-reconfigure-config-init-mutex-dev python3-dynamic-reconfigure
  libactionlib-dev libactionlib-msgs-dev libmove-base-msgs-dev python3-actionlib python3-move-base-msgs
  libpcl-conversions-dev liboctomap-dev libompl-dev
  # <depend>: system libraries (eigen, boost, yaml-cpp, libpcl-all-dev, libopencv-dev, libfreenect-dev)
  libeigen3-dev libboost-dev libyaml-cpp-dev libpcl-dev libopencv-dev libfreenect-dev
  # <exec_depend>: launch files and scripts (robot_state_publisher, rviz, roslaunch, rospy,
  # python3-numpy, python3-matplotlib, python3-yaml)
  ros-robot-state-publisher rviz python3-roslaunch python3-rosmaster python3-rosgraph rosout
  python3-rospy python3-numpy python3-matplotlib python3-yaml
  # <test_depend> (rostest, roslaunch, rosbash, genpy, python3-pil, xvfb, gtest); xauth and
  # libgl1-mesa-dri have no package.xml key: the display and GL driver rviz needs under Xvfb
  python3-rostest rosbash python3-genpy python3-pil xvfb xauth libgl1-mesa-dri googletest libgtest-dev
  # no package.xml key: command-line tools of the README's workflow (rostopic, rosservice, rosnode,
  # rosparam, tf2_tools' view_frames). The README's optional rosdiagnostic (with
  # python3-diagnostic-msgs, which Debian's rosdiagnostic needs but does not depend on) is not here.
  python3-rostopic python3-rosservice python3-rosnode python3-rosparam tf2-tools
  # no package.xml key (rosdep has none): fakenect-record and the fakenect wrapper, to record
  # and replay a Kinect (README, real hardware); the tests need only libfreenect-dev's fakenect
  libfreenect-bin
)
# One dpkg-query for the whole list (one per package took seconds of every no-op build); it
# names unknown packages on stderr and exits 1, so its status is ignored.
installed=" $({ dpkg-query -W -f='${Package}=${Status}\n' "${PKGS[@]}" 2>/dev/null || true; } \
  | sed -n 's/=install ok installed$//p' | tr '\n' ' ') "
missing=()
for p in "${PKGS[@]}"; do
  [[ "$installed" == *" $p "* ]] || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "[install_deps] installing ${#missing[@]} Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
