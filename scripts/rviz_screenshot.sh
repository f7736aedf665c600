#!/usr/bin/env bash
# Takes the README's rviz screenshot (issue 6; not part of CI): the node on the default
# scene with rviz and config/droplet_sph.rviz under a virtual X server (xvfb-run), then a
# capture of the screen after WAIT seconds.  Needs xvfb, imagemagick and rviz:
#   apt-get install xvfb imagemagick rviz
#   bash scripts/rviz_screenshot.sh [OUT.png] [WAIT]
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-$PWD/doc/rviz.png}
WAIT=${2:-40}
mkdir -p "$(dirname "$OUT")"
export PATH=/usr/bin:$PATH
export ROS_HOME=$PWD/build/ros_home ROS_LOG_DIR=$PWD/build/ros_home/log
mkdir -p "$ROS_LOG_DIR"
set +u
source build/devel/setup.bash
set -u
PORT=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$PORT ROS_HOSTNAME=127.0.0.1
# rviz renders with Mesa's software OpenGL under Xvfb.
export LIBGL_ALWAYS_SOFTWARE=1
xvfb-run -a -s "-screen 0 1200x900x24" bash -c "
  roslaunch -p $PORT droplet_sph droplet_sph.launch rviz:=true > $ROS_LOG_DIR/screenshot_launch.log 2>&1 &
  sleep $WAIT
  import -window root '$OUT'
  kill %1; wait
"
echo "rviz_screenshot: wrote $OUT"
