# Sourced by main.sh and rviz_screenshot.sh (from the repository root, after a build):
# Debian's ROS tools on PATH, logs under build/, the package's devel space (devel/), and a master
# of this job's own on a free port ($PORT, $ROS_MASTER_URI).
export PATH=/usr/bin:$PATH
export ROS_HOME=$PWD/build/ros_home ROS_LOG_DIR=$PWD/build/ros_home/log
mkdir -p "$ROS_LOG_DIR"
set +u
source devel/setup.bash
set -u
PORT=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$PORT ROS_HOSTNAME=127.0.0.1
