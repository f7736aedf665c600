#!/usr/bin/env bash
# Installs the Debian 12 packages droplet_sph needs; skips what is already installed.
set -euo pipefail
PACKAGES=(
  # build + core
  build-essential cmake pkg-config git
  libeigen3-dev libhdf5-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
  # ROS 1 from Debian's archive (node, messages, rostest)
  catkin ros-base-dev libroscpp-dev libstd-msgs-dev libsensor-msgs-dev libstd-srvs-dev
  ros-message-generation librostest-dev python3-rostest python3-roslaunch python3-rosbag librosbag-dev
  rosbash python3-sensor-msgs  # rostopic echo / hz of the PointCloud2 topic
  libdynamic-reconfigure-config-init-mutex-dev python3-dynamic-reconfigure  # live tuning (cfg/)
  libvisualization-msgs-dev python3-visualization-msgs libtf2-ros-dev  # rviz markers, static TF
  python3-tf2-msgs  # rostopic echo /tf_static (a replayed bag)
  libdiagnostic-msgs-dev python3-diagnostic-msgs libros-rosgraph-msgs-dev python3-rosgraph-msgs python3-std-srvs
  # tools, plots
  hdf5-tools python3-h5py python3-matplotlib python3-numpy
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
SUDO=""
if (( EUID != 0 )); then SUDO="sudo"; fi
# roslaunch resolves "localhost"; a minimal root file system may have no /etc/hosts entry.
if ! getent hosts localhost > /dev/null; then
  echo "setup: adding 127.0.0.1 localhost to /etc/hosts (roslaunch needs it)"
  echo "127.0.0.1 localhost" | $SUDO tee -a /etc/hosts > /dev/null
fi
if (( ${#missing[@]} == 0 )); then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
