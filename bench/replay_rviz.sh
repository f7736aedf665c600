#!/usr/bin/env bash
# A recorded bag replayed into rviz, as a user does after the run: the launch file records the
# default scene for RECORD seconds (its recorder stores /tf_static with the topics), the launch
# is stopped, and under a virtual X server `rosbag play --loop` feeds rviz with
# config/droplet_sph.rviz (fixed frame world) with no node running; after WAIT seconds a
# screenshot goes to OUT. Not part of CI: needs xvfb, imagemagick and rviz
# (apt-get install xvfb imagemagick rviz), which setup.sh does not install.
#   bash bench/replay_rviz.sh [OUT.png] [RECORD] [WAIT]
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-$PWD/doc/rviz_replay.png}
RECORD=${2:-8}
WAIT=${3:-25}
mkdir -p "$(dirname "$OUT")"
source scripts/ros_env.sh
WORK=$PWD/build/replay_rviz
rm -rf "$WORK" && mkdir -p "$WORK"
roscore -p "$PORT" > "$WORK/roscore.log" 2>&1 &
MASTER=$!
trap 'pkill -f -- "$WORK/" 2>/dev/null; pkill -f -- "-p $PORT" 2>/dev/null; kill $MASTER 2>/dev/null; wait 2>/dev/null' EXIT
for _ in $(seq 50); do rosparam list > /dev/null 2>&1 && break; sleep 0.2; done
roslaunch -p "$PORT" droplet_sph droplet_sph.launch record:="$WORK/run.bag" > "$WORK/launch.log" 2>&1 &
LAUNCH=$!
sleep "$RECORD"
kill -INT "$(pgrep -f -- "roslaunch -p $PORT droplet_sph" | head -1)"
wait $LAUNCH || true
rosbag info "$WORK/run.bag" | grep -E "^(duration|messages)|/tf_static|particles"
rosnode list 2>/dev/null | grep -q droplet_sph && { echo "replay_rviz: the node is still up"; exit 1; }
export LIBGL_ALWAYS_SOFTWARE=1  # rviz renders with Mesa's software OpenGL under Xvfb
xvfb-run -a -s "-screen 0 1200x900x24" bash -c "
  rosbag play -q --loop '$WORK/run.bag' > '$WORK/play.log' 2>&1 &
  rviz -d config/droplet_sph.rviz > '$WORK/rviz.log' 2>&1 &
  sleep $WAIT
  import -window root '$OUT'
  kill %1 %2; wait
"
echo "replay_rviz: wrote $OUT (rviz log: $WORK/rviz.log)"
