#!/usr/bin/env bash
# Installs the Debian 12 packages wheelchair_nav needs (ROS 1 from Debian's own archive).
# Idempotent: does nothing when everything is present. Uses sudo when not root.
set -euo pipefail
PKGS=(
  build-essential cmake pkg-config
  ros-base-dev catkin python3-catkin-pkg python3-rospkg python3-empy
  python3-roslaunch python3-rostest python3-rosbag python3-rosnode python3-rostopic python3-rosparam
  python3-rosmaster python3-rosgraph rosout rosbash
  librosbag-dev libvisualization-msgs-dev libmessage-filters-dev libtf2-ros-dev libtf2-eigen-dev libtf2-geometry-msgs-dev libtf2-sensor-msgs-dev tf2-tools
  libdepth-image-proc-dev libimage-transport-dev libcv-bridge-dev
  libpcl-dev libpcl-conversions-dev libopencv-dev libeigen3-dev libyaml-cpp-dev
  libompl-dev liboctomap-dev
  libdiagnostic-updater-dev libdiagnostic-msgs-dev libdynamic-reconfigure-config-init-mutex-dev python3-dynamic-reconfigure
  libactionlib-dev libactionlib-msgs-dev libmove-base-msgs-dev python3-actionlib python3-move-base-msgs
  ros-robot-state-publisher rviz xvfb xauth libgl1-mesa-dri python3-pil python3-rospy python3-geometry-msgs
  googletest libgtest-dev
  python3-numpy python3-matplotlib python3-yaml
  python3-nav-msgs python3-sensor-msgs python3-std-srvs python3-tf2-msgs python3-visualization-msgs
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "[install_deps] installing ${#missing[@]} Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
