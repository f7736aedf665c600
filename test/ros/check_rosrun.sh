#!/usr/bin/env bash
# rosrun and roslaunch as a user types them, under a real master:
#  1. from the devel space: rosrun droplet_sph droplet_sph_node, its topics decoded by
#     rostopic (the PointCloud2 too: python3-sensor-msgs), a rosbag of it drawn by
#     scripts/plot_bag.py, a recording cut by SIGKILL recovered by rosbag reindex,
#     ~load_checkpoint continuing a CLI checkpoint bit-identically, and the node registering
#     again with a restarted master;
#  2. from the install space `cmake --install BUILD_DIR` makes (at the configured
#     CMAKE_INSTALL_PREFIX: catkin writes its setup files there), in a clean environment:
#     rospack finds the installed package, rosrun and roslaunch start the installed node.
# Each run: the default scene cut to t = END, exit_at_end, so the node exits 0 by itself.
#   check_rosrun.sh SOURCE_DIR BUILD_DIR DEVEL_DIR WORK_DIR
set -euo pipefail
SRC=$1 BUILD=$2 DEVEL=$3 WORK=$4
END=${END:-0.02}
rm -rf "$WORK" && mkdir -p "$WORK"
sed "s/^time: .*/time: {dt: 7e-5, end: $END}/" "$SRC/config/scenes/default.yaml" > "$WORK/short.yaml"
# The devel-space node runs all through the recordings (a finished node publishes only once a
# second): a run far longer than the test.
sed "s/^time: .*/time: {dt: 7e-5, end: 100}/" "$SRC/config/scenes/default.yaml" > "$WORK/long.yaml"
fail() { echo "check_rosrun: $*"; exit 1; }

# A master of our own on a free port; everything started in a clean environment.
PORT=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
in_env() {  # SETUP_BASH COMMAND...: run COMMAND with only that setup file sourced
  local setup=$1; shift
  env -i PATH=/usr/bin:/bin HOME="$WORK" ROS_HOME="$WORK/ros_home" ROS_HOSTNAME=127.0.0.1 \
    ROS_MASTER_URI=http://127.0.0.1:$PORT bash -c "source '$setup' && exec $*"
}
in_env "$DEVEL/setup.bash" "roscore -p $PORT" > "$WORK/roscore.log" 2>&1 &
MASTER=$!
# On any exit: the nodes started here (their command lines name WORK), the master, its children.
trap 'pkill -f -- "$WORK/" 2>/dev/null; pkill -f -- "-p $PORT" 2>/dev/null; kill $MASTER 2>/dev/null; wait 2>/dev/null' EXIT
for _ in $(seq 50); do in_env "$DEVEL/setup.bash" rosparam list > /dev/null 2>&1 && break; sleep 0.2; done

# 1. devel space: rosrun, then the topics as rostopic reads them.
in_env "$DEVEL/setup.bash" "rosrun droplet_sph droplet_sph_node _scene:=$WORK/long.yaml _exit_at_end:=false _data_root:=$WORK" \
  > "$WORK/devel_node.log" 2>&1 &
NODE=$!
in_env "$DEVEL/setup.bash" "timeout 30 rostopic echo -n 1 /droplet_sph_node/contact_angle" > "$WORK/angle.txt" \
  || fail "rostopic echo contact_angle failed (devel space): $(tail -3 "$WORK/devel_node.log")"
grep -q "theta_d_deg: 59.99" "$WORK/angle.txt" || fail "contact_angle without theta_d_deg 60: $(head -20 "$WORK/angle.txt")"
in_env "$DEVEL/setup.bash" "timeout 30 rostopic echo -n 1 --noarr /droplet_sph_node/particles" > "$WORK/cloud.txt" 2>&1 \
  || fail "rostopic echo of the PointCloud2 failed: $(tail -3 "$WORK/cloud.txt")"
grep -q "point_step: 36" "$WORK/cloud.txt" || fail "PointCloud2 not decoded: $(head -20 "$WORK/cloud.txt")"
# A recording of the running node, drawn by scripts/plot_bag.py.
in_env "$DEVEL/setup.bash" "rosbag record --duration=3 -O $WORK/run.bag /droplet_sph_node/contact_angle /droplet_sph_node/spread_factor /droplet_sph_node/status" \
  > "$WORK/record.log" 2>&1 || fail "rosbag record failed: $(tail -3 "$WORK/record.log")"
/usr/bin/python3 "$SRC/scripts/plot_bag.py" "$WORK/run.bag" "$WORK/run.png" > "$WORK/plot.txt" 2>&1 \
  || fail "plot_bag failed: $(tail -3 "$WORK/plot.txt")"
grep -q "plot_bag: $WORK/run.png (/droplet_sph_node): [1-9][0-9]* contact_angle" "$WORK/plot.txt" \
  || fail "plot_bag summary: $(cat "$WORK/plot.txt")"
[[ $(stat -c %s "$WORK/run.png") -gt 20000 ]] || fail "plot_bag wrote no real figure: $(ls -l "$WORK/run.png")"
# A recording cut by SIGKILL (no index written: run_killed.bag.active) is recovered by
# `rosbag reindex` and then reads and plots like any bag.
# rosbag writes in chunks (768 KB by default) and SIGKILL loses the unwritten one: with the
# particle cloud (~0.8 MB/s at 10 Hz here) most of 4 s is on disk.
in_env "$DEVEL/setup.bash" "rosbag record -O $WORK/run_killed.bag /droplet_sph_node/contact_angle /droplet_sph_node/spread_factor /droplet_sph_node/status /droplet_sph_node/particles" \
  > "$WORK/record_killed.log" 2>&1 &
REC=$!
sleep 4
pkill -9 -f "$WORK/run_killed.bag"; wait $REC 2>/dev/null || true  # the rosbag wrapper and its recorder
[[ -f $WORK/run_killed.bag.active ]] || fail "no .bag.active left by the killed recorder: $(ls "$WORK")"
in_env "$DEVEL/setup.bash" "rosbag reindex $WORK/run_killed.bag.active" > "$WORK/reindex.log" 2>&1 \
  || fail "rosbag reindex failed: $(tail -3 "$WORK/reindex.log")"
/usr/bin/python3 "$SRC/scripts/plot_bag.py" "$WORK/run_killed.bag.active" "$WORK/run_killed.png" > "$WORK/plot_killed.txt" 2>&1 \
  || fail "plot_bag of the reindexed bag failed: $(tail -3 "$WORK/plot_killed.txt")"
grep -q "): [1-9][0-9]* contact_angle" "$WORK/plot_killed.txt" || fail "reindexed bag: $(cat "$WORK/plot_killed.txt")"
echo "check_rosrun: a recording killed by SIGKILL was recovered by rosbag reindex ($(grep -o '[0-9]* contact_angle' "$WORK/plot_killed.txt") messages)"
# ~load_checkpoint continues a CLI checkpoint bit-identically: the CLI runs
# 50 steps of the default scene (fixed dt), checkpointing every 20; the node, paused, loads
# the step-40 checkpoint, takes 10 steps and saves a snapshot, which must equal the CLI's
# step-50 frame to the last bit.
RUN=$DEVEL/lib/droplet_sph/droplet_sph_run
"$RUN" "$SRC/config/scenes/default.yaml" --out "$WORK/cli" --end-time 0.0035 --checkpoint-every 0.0014 --set time.dt=7e-5 \
  --set output.frame_interval=0.0007 --threads 1 > "$WORK/cli.log" 2>&1 || fail "CLI run failed: $(tail -3 "$WORK/cli.log")"
call() { in_env "$DEVEL/setup.bash" "rosservice call /droplet_sph_node/$1 \"$2\""; }
call control "{command: pause}" > /dev/null
reply=$(call load_checkpoint "{path: '$WORK/cli/checkpoint.h5'}")
grep -q "success: True" <<< "$reply" || fail "load_checkpoint refused: $reply"
grep -q "step 40" <<< "$reply" || fail "load_checkpoint did not start at step 40: $reply"
bad=$(call load_checkpoint "{path: '$WORK/none.h5'}")
grep -q "success: False" <<< "$bad" || fail "a missing checkpoint was accepted: $bad"
wait_step() {  # until ~status reports step $1 (at most 100 tries)
  for _ in $(seq 100); do
    in_env "$DEVEL/setup.bash" "rostopic echo -n 1 /droplet_sph_node/status/step" 2>/dev/null | grep -q "^$1$" && return
    sleep 0.1
  done
}
wait_step 40  # the load is applied by the solver thread
call control "{command: step, steps: 10}" > /dev/null
wait_step 50
call save_snapshot "{path: '$WORK/snapshot.h5'}" | grep -q "success: True" || fail "save_snapshot failed"
/usr/bin/python3 - "$WORK/cli/run.h5" "$WORK/snapshot.h5" <<'PY' || fail "the node's continued run differs from the CLI's"
import sys
import h5py
import numpy as np
a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
fa = a["frames"][max(a["frames"].keys(), key=int)]
fb = b["frames"]["0"]
ok = fa.attrs["time"] == fb.attrs["time"]
print("check_rosrun: CLI step 50 at t = %r, node at t = %r" % (fa.attrs["time"], fb.attrs["time"]))
for name in ("x", "y", "vx", "vy", "p", "rho", "phase", "id"):
    same = np.array_equal(fa[name][:], fb[name][:])
    ok = ok and same
    if not same:
        print("  %s differs: max |diff| %g" % (name, np.max(np.abs(fa[name][:] - fb[name][:]))))
sys.exit(0 if ok else 1)
PY
echo "check_rosrun: ~load_checkpoint continued the CLI's checkpoint bit-identically"

# The master restarted under the running node: it registers again and keeps serving.
kill $MASTER; wait $MASTER 2>/dev/null || true
pkill -f "rosmaster --core -p $PORT" 2>/dev/null || true
sleep 1
in_env "$DEVEL/setup.bash" "roscore -p $PORT" > "$WORK/roscore2.log" 2>&1 &
MASTER=$!
call control "{command: resume}" > /dev/null 2>&1 || true  # the new master may not be up yet
ok=0
for _ in $(seq 60); do
  if in_env "$DEVEL/setup.bash" "timeout 5 rostopic echo -n 1 /droplet_sph_node/status/state" 2>/dev/null | grep -q .; then ok=1; break; fi
  sleep 0.5
done
(( ok )) || fail "no ~status from the node after the master restarted: $(tail -3 "$WORK/devel_node.log")"
reply=$(call control "{command: pause}")
grep -q "success: True" <<< "$reply" || fail "~control after the master restart: $reply"
grep -q "registered again" "$WORK/devel_node.log" || fail "the node did not say it registered again"
echo "check_rosrun: after a master restart the node registered again (topics and services)"
in_env "$DEVEL/setup.bash" "rosnode kill /droplet_sph_node" > /dev/null
wait $NODE || fail "the node did not shut down cleanly on rosnode kill: $(tail -3 "$WORK/devel_node.log")"
echo "check_rosrun: devel space: rosrun started the node, contact_angle and the PointCloud2 decoded"

# 2. install space, in an environment with nothing of the devel space.
PREFIX=$(sed -n 's/^CMAKE_INSTALL_PREFIX:PATH=//p' "$BUILD/CMakeCache.txt")
rm -rf "$PREFIX"
cmake --install "$BUILD" > "$WORK/install.log" 2>&1 || fail "cmake --install failed: $(tail -5 "$WORK/install.log")"
INST=$PREFIX/setup.bash
found=$(in_env "$INST" "rospack find droplet_sph")
[[ $found == "$PREFIX/share/droplet_sph" ]] || fail "rospack find droplet_sph gave '$found', not the install space"
in_env "$INST" "timeout 120 rosrun droplet_sph droplet_sph_node _scene:=$WORK/short.yaml _exit_at_end:=true" \
  > "$WORK/install_rosrun.log" 2>&1 || fail "rosrun from the install space failed: $(tail -5 "$WORK/install_rosrun.log")"
grep -q "finished at t = $END" "$WORK/install_rosrun.log" || fail "installed node (rosrun) did not finish: $(tail -5 "$WORK/install_rosrun.log")"
in_env "$INST" "timeout 120 roslaunch -p $PORT droplet_sph droplet_sph.launch scene:=$WORK/short.yaml exit_at_end:=true" \
  > "$WORK/install_roslaunch.log" 2>&1 || fail "roslaunch from the install space failed: $(tail -5 "$WORK/install_roslaunch.log")"
grep -q "finished at t = $END" "$WORK/install_roslaunch.log" || fail "installed node (roslaunch) did not finish: $(tail -5 "$WORK/install_roslaunch.log")"
grep -q "$PREFIX/lib/droplet_sph/droplet_sph_node" <(in_env "$INST" "rosrun --prefix 'echo' droplet_sph droplet_sph_node" 2>&1) \
  || fail "rosrun in the install space does not resolve to the installed binary"
echo "check_rosrun: install space: rospack, rosrun and roslaunch use $PREFIX"

# 3. With the install space present, the devel space still resolves to its own files (no
#    "multiple files named" from roslaunch, no choice prompt from rosrun).
in_env "$DEVEL/setup.bash" "roslaunch --files droplet_sph droplet_sph.launch" > "$WORK/devel_files.txt" 2>&1 \
  || fail "roslaunch from the devel space with an install space present: $(tail -3 "$WORK/devel_files.txt")"
grep -q "^$SRC/launch/droplet_sph.launch" "$WORK/devel_files.txt" || fail "devel roslaunch resolved to: $(cat "$WORK/devel_files.txt")"
grep -q "$DEVEL/lib/droplet_sph/droplet_sph_node" <(in_env "$DEVEL/setup.bash" "rosrun --prefix 'echo' droplet_sph droplet_sph_node" 2>&1 < /dev/null) \
  || fail "rosrun from the devel space does not resolve to the devel binary alone"
echo "check_rosrun: devel space unaffected by the install space"
