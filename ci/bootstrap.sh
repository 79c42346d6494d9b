#!/usr/bin/env bash
# Installs every Debian package vireloc needs (idempotent), then configures and
# builds Release with Ninja into build/. Safe to run again: apt-get skips what is
# installed and Ninja rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  g++ cmake ninja-build pkg-config ccache python3 python3-onnx
  libopencv-dev libeigen3-dev libceres-dev libembree-dev libosmesa6-dev
  libassimp-dev libompl-dev libboost-serialization-dev libboost-filesystem-dev
  libboost-system-dev catch2 nlohmann-json3-dev libyaml-cpp-dev libyaml-dev libminizip-dev
  sweethome3d-furniture plasma-workspace-wallpapers opencv-doc mate-backgrounds unzip
  chromium doxygen libcli11-dev slurm-wlm munge parallel
  # ROS 1 (ros/): bags, the message headers, cv_bridge, tf2; roscpp for the node, and
  # roscore / rosbag / rostopic for its test
  librosbag-dev libroscpp-dev libsensor-msgs-dev libgeometry-msgs-dev libnav-msgs-dev
  libstd-msgs-dev libtf2-msgs-dev libtf2-dev libtf2-ros-dev libstd-srvs-dev
  libdiagnostic-msgs-dev libcv-bridge-dev ros-core python3-rosbag python3-rostopic
  python3-geometry-msgs libbz2-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "bootstrap: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

BUILD_DIR="${VIRELOC_BUILD_DIR:-build}"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache ${VIRELOC_CMAKE_ARGS:-}
cmake --build "$BUILD_DIR" -j "$(nproc)"
