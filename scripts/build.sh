#!/usr/bin/env bash
# Configures and builds droplet_sph (core, CLI, tests, ROS layer) into build/, with the
# catkin devel space (executables, generated messages, setup.bash) in devel/: outside
# build/, which rosrun skips. `cmake --install build` then writes the install space to
# build/.install: rosrun skips build/ and roslaunch skips hidden folders when they search the
# package folder, so neither finds the installed copies from the devel space. BUILD_DIR (its
# devel space then BUILD_DIR/devel) and CMAKE_ARGS may be set by the caller.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
DEVEL_DIR=$PWD/devel
[[ $BUILD_DIR == build ]] || DEVEL_DIR=$PWD/$BUILD_DIR/devel
# ROS' Python tools must come from Debian's python3, not a pyenv shim on PATH.
export PATH=/usr/bin:$PATH
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DCATKIN_DEVEL_PREFIX="$DEVEL_DIR" \
  -DCMAKE_INSTALL_PREFIX="$PWD/$BUILD_DIR/.install" \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 ${CMAKE_ARGS:-} > "$BUILD_DIR.cmake.log" 2>&1 \
  || { cat "$BUILD_DIR.cmake.log"; exit 1; }
cmake --build "$BUILD_DIR" -j "$(nproc)"
