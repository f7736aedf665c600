#!/usr/bin/env bash
# Configures and builds droplet_sph (core, CLI, tests, ROS layer) into build/.
# BUILD_DIR and CMAKE_ARGS may be set by the caller.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
# ROS' Python tools must come from Debian's python3, not a pyenv shim on PATH.
export PATH=/usr/bin:$PATH
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 ${CMAKE_ARGS:-} > "$BUILD_DIR.cmake.log" 2>&1 \
  || { cat "$BUILD_DIR.cmake.log"; exit 1; }
cmake --build "$BUILD_DIR" -j "$(nproc)"
