#!/usr/bin/env bash
# The main job: install what is needed, build, and run the ROS node on the default scene
# to its end under roslaunch (its own master), recording a bag of all node topics and the
# HDF5 output; then print the final contact angle and spread factor against the exact cap.
# Output: out/default/ (run.bag, run.h5, run.xdmf, summary.json).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
OUT=${OUT:-$PWD/out/default}
rm -rf "$OUT" && mkdir -p "$OUT"
export PATH=/usr/bin:$PATH
export ROS_HOME=$PWD/build/ros_home ROS_LOG_DIR=$PWD/build/ros_home/log
mkdir -p "$ROS_LOG_DIR"
set +u
source build/devel/setup.bash
set -u
# A free port for this job's own master.
PORT=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$PORT ROS_HOSTNAME=127.0.0.1
roslaunch -p "$PORT" droplet_sph droplet_sph.launch exit_at_end:=true \
  record:="$OUT/run.bag" output_dir:="$OUT" "$@"
echo "main: outputs in $OUT: $(cd "$OUT" && ls | tr '\n' ' ')"
/usr/bin/python3 - "$OUT/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print("main: %s, %d fluid particles, %d steps to t = %g, %.0f s wall" % (
    s["scene"], s["particles"], s["steps"], s["sim_time"], s["wall_time_s"]))
for n in ("contact_angle_fit_deg", "spread_factor", "drop_height", "fit_radius", "pressure_jump"):
    v, e = s.get(n), s.get(n + "_exact")
    if v is not None and e is not None:
        print("  %-22s %10.4f   target %10.4f   (%+.2f%%)" % (n, v, e, 100 * (v / e - 1)))
PY
