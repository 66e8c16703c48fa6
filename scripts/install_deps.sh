#!/usr/bin/env bash
# Installs every Debian package kgrasp builds, tests or benchmarks with.
# Idempotent: installs only what is missing; apt-get update runs only then.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libeigen3-dev libnlopt-cxx-dev libceres-dev libpcl-dev libfcl-dev
  libboost-dev libboost-filesystem-dev libhdf5-dev libassimp-dev
  libcli11-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
  libmujoco-dev libembree-dev liborocos-kdl-dev libcairo2-dev libpng-dev
  libopencv-contrib-dev libcgal-dev clang-format clang libclang-rt-14-dev
  # ROS 1 (ros/): roscpp, rosbag, tf2, actionlib, the message packages, the
  # message generators, roscore/roslaunch and rostest.
  libroscpp-dev librosbag-dev libtf2-ros-dev libactionlib-dev
  libstd-msgs-dev libgeometry-msgs-dev libsensor-msgs-dev libtrajectory-msgs-dev
  libvisualization-msgs-dev libactionlib-msgs-dev libpcl-msgs-dev libtf2-msgs-dev
  ros-std-msgs ros-geometry-msgs ros-sensor-msgs ros-trajectory-msgs ros-visualization-msgs
  ros-actionlib-msgs ros-message-generation python3-genmsg python3-gencpp catkin
  python3-rosmaster python3-roslaunch python3-rostest python3-rosbag python3-rostopic
  nodejs chromium
)
# npm: Debian's package, unless node came with its own (NodeSource's nodejs).
command -v npm >/dev/null || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  "$(dirname "$0")/install_js_deps.sh"
  exit 0
fi

echo "install_deps: installing ${#missing[@]} package(s): ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
"$(dirname "$0")/install_js_deps.sh"
