#!/usr/bin/env bash
# The main job: install what is needed, build, and run the ROS node on the default scene
# to its end under roslaunch (its own master), recording a bag of all node topics and the
# HDF5 output; then print the final contact angle and spread factor against the exact cap.
# Output: out/default/ (run.bag, run.png (scripts/plot_bag.py), run.h5, run.xdmf, summary.json).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
OUT=${OUT:-$PWD/out/default}
rm -rf "$OUT" && mkdir -p "$OUT"
source scripts/ros_env.sh
roslaunch -p "$PORT" droplet_sph droplet_sph.launch exit_at_end:=true \
  record:="$OUT/run.bag" output_dir:="$OUT" "$@"
/usr/bin/python3 scripts/plot_bag.py "$OUT/run.bag" "$OUT/run.png"
echo "main: outputs in $OUT: $(cd "$OUT" && ls | tr '\n' ' ')"
echo "main: plot of the recording: $OUT/run.png"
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
