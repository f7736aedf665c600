#!/usr/bin/env bash
# Installs what is needed, builds, and runs every test; exits nonzero if any fails.
#  1. the full package (core + CLI + ROS layer) in build/, all tests with ctest;
#  2. the core alone (DROPLET_SPH_WITH_ROS=OFF) in build/core/, to prove the numerics
#     build and pass without ROS (the unit tests; the slow validation cases run once, in 1);
#  3. the core unit tests once more under AddressSanitizer + UndefinedBehaviorSanitizer
#     in build/asan/ (any report fails the run).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH=/usr/bin:$PATH
export ROS_HOME=$PWD/build/ros_home ROS_LOG_DIR=$PWD/build/ros_home/log
mkdir -p "$ROS_LOG_DIR"
# ROS nodes advertise 127.0.0.1: a fresh machine may not resolve its own host name.
export ROS_HOSTNAME=127.0.0.1
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}

bash scripts/build.sh
(cd build && ctest --output-on-failure -j 1)

BUILD_DIR=build/core CMAKE_ARGS="-DDROPLET_SPH_WITH_ROS=OFF -DDROPLET_SPH_BUILD_BENCH=OFF" bash scripts/build.sh
(cd build/core && ctest --output-on-failure -j 1 -R '^unit\.')

SAN="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDROPLET_SPH_WITH_ROS=OFF -DDROPLET_SPH_BUILD_BENCH=OFF \
  -DCMAKE_CXX_FLAGS="$SAN" -DCMAKE_EXE_LINKER_FLAGS="$SAN" -DCMAKE_SHARED_LINKER_FLAGS="$SAN" > build/asan.cmake.log 2>&1 \
  || { cat build/asan.cmake.log; exit 1; }
cmake --build build/asan -j "$(nproc)" --target core_tests
# libgomp keeps its thread pool to exit: not a leak of ours.
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  build/asan/devel/lib/droplet_sph/core_tests
echo "test: all tests passed"
