#!/usr/bin/env bash
# Takes the README's rviz screenshot (doc/rviz.png; not part of CI): the node on the default
# scene with rviz and config/droplet_sph.rviz under a virtual X server (xvfb-run), then a
# capture of the screen after WAIT seconds.  Needs xvfb, imagemagick and rviz:
#   apt-get install xvfb imagemagick rviz
#   bash scripts/rviz_screenshot.sh [OUT.png] [WAIT]
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-$PWD/doc/rviz.png}
WAIT=${2:-40}
mkdir -p "$(dirname "$OUT")"
source scripts/ros_env.sh
# rviz renders with Mesa's software OpenGL under Xvfb.
export LIBGL_ALWAYS_SOFTWARE=1
xvfb-run -a -s "-screen 0 1200x900x24" bash -c "
  roslaunch -p $PORT droplet_sph droplet_sph.launch rviz:=true > $ROS_LOG_DIR/screenshot_launch.log 2>&1 &
  sleep $WAIT
  import -window root '$OUT'
  kill %1; wait
"
echo "rviz_screenshot: wrote $OUT"
