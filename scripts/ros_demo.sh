#!/usr/bin/env bash
# `make ros-demo`: the grasping system as ROS nodes against the simulated
# hardware. Builds the mug and wine glass bundles (cached), starts a roscore
# of its own on a free port of 127.0.0.1 (ROS_HOME and ROS_LOG_DIR in a
# temporary folder, stopped by its pid at the end), launches
# ros/launch/system.launch (sim_hardware, perception, grasp_task) for
# EPISODES episodes (default 20) of `kgrasp experiment --objects
# mug,wine_glass --seed SEED`, then runs that experiment in-process on the
# same bundles and seeds for comparison.
set -euo pipefail
kgrasp=${1:-build/kgrasp}
out=${2:-out}
episodes=${EPISODES:-20}
seed=${SEED:-1}
build=$(dirname "$kgrasp")
bundles="$out/ros_bundles"
mkdir -p "$bundles" "$out/ros_demo"
bundles=$(cd "$bundles" && pwd)

echo "== model bundles (mug, wine glass)"
for name in mug wine_glass; do
  "$kgrasp" bundle build --object "$name" -o "$bundles/$name.h5"
done

# roscore and roslaunch are Debian's Python programs (not the pyenv python3).
export PATH=/usr/bin:$PATH
tmp=$(mktemp -d)
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1 ROS_HOME=$tmp/home ROS_LOG_DIR=$tmp/log
export ROS_PACKAGE_PATH=$(cd "$build/ros" && pwd)${ROS_PACKAGE_PATH:+:$ROS_PACKAGE_PATH}
unset ROS_HOSTNAME
roscore -p "$port" > "$tmp/roscore.log" 2>&1 &
core=$!
cleanup() {
  kill -INT "$core" 2> /dev/null || true
  wait "$core" 2> /dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT
for _ in $(seq 200); do
  if /usr/bin/python3 -c "import socket; socket.create_connection(('127.0.0.1', $port), 0.2)" 2> /dev/null; then break; fi
  sleep 0.1
done

echo "== $episodes episodes over ROS (roscore on 127.0.0.1:$port): sim_hardware, perception, grasp_task"
roslaunch --wait kgrasp_ros system.launch bundles:="$bundles" episodes:="$episodes" seed:="$seed" \
  2>&1 | grep -E '^(episode|over ROS)' | tee "$out/ros_demo/ros_episodes.txt"

echo "== the same $episodes episodes in-process: kgrasp experiment --seed $seed"
"$kgrasp" experiment --objects mug,wine_glass --trials "$episodes" --seed "$seed" --bundles "$bundles" \
  --json "$out/ros_demo/experiment.json" | tee "$out/ros_demo/experiment.txt"
