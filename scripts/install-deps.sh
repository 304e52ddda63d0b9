#!/usr/bin/env bash
# Installs the Debian 12 packages trispace needs to build, test, plot and replay (chromium runs
# the replay page's browser tests).
# As root it runs apt-get itself; otherwise it prints the one command to run.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libtinyxml2-dev
  liburdfdom-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libmujoco-dev libqhull-dev libalglib-dev r-cran-quadprog
  libopenmpi-dev openmpi-bin
  python3-matplotlib python3-numpy python3-yaml
  chromium
  pybind11-dev python3-dev python3-pytest
  ros-core libroscpp-dev libsensor-msgs-dev libgeometry-msgs-dev libvisualization-msgs-dev libtf2-msgs-dev
  python3-rospy python3-sensor-msgs
  cyclonedds-dev cyclonedds-tools
  clang-14 libclang-rt-14-dev libfuzzer-14-dev
  strace
)
# node and npm build the 3D replay page (viewer/). Debian's npm conflicts with a nodejs from
# elsewhere, so both are installed only when there is no npm at all.
if ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "install-deps: these Debian packages are missing: ${missing[*]}" >&2
  echo "install-deps: run this once, then try again:" >&2
  echo "  sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi
