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
