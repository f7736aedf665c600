#!/usr/bin/env bash
# What streaming and recording cost (not in CI): the default scene (or
# SCENE) to sim time END (default 1) headless (droplet_sph_run --threads THREADS) and as the
# node under roslaunch with the bag recorder (publish_rate 10 Hz, all node topics, output_dir
# on), ROUNDS times alternating (default 2), on one machine. Per run: wall time, particle-
# steps/s (fluid particles x steps / wall, from summary.json), real-time factor; the node's
# throughput against the CLI's mean; the CPU seconds of the recorder. Node environment:
# NODE_ENV (e.g. "OMP_WAIT_POLICY=passive") to compare settings; RECORD=0 runs the node without
# the recorder, NODE_ARGS adds roslaunch arguments. Prints a Markdown table.
#   bash bench/node_overhead.sh [ROUNDS]
set -euo pipefail
cd "$(dirname "$0")/.."
ROUNDS=${1:-2}
SCENE=${SCENE:-config/scenes/default.yaml}
END=${END:-1}
THREADS=${THREADS:-2}
OUT=bench/out/node_overhead
rm -rf "$OUT" && mkdir -p "$OUT"
[[ -x devel/lib/droplet_sph/droplet_sph_node ]] || bash scripts/build.sh >&2
/usr/bin/python3 - "$SCENE" "$END" "$OUT/scene.yaml" <<'PY'
import sys, yaml
s = yaml.safe_load(open(sys.argv[1]))
s.setdefault("time", {})["end"] = float(sys.argv[2])
yaml.safe_dump(s, open(sys.argv[3], "w"), default_flow_style=None)
PY
source scripts/ros_env.sh
for r in $(seq 1 "$ROUNDS"); do
  OMP_NUM_THREADS=$THREADS devel/lib/droplet_sph/droplet_sph_run "$OUT/scene.yaml" --out "$OUT/cli$r" --threads "$THREADS" \
    > "$OUT/cli$r.log" 2>&1
  mkdir -p "$OUT/node$r"
  env OMP_NUM_THREADS=$THREADS ${NODE_ENV:-} roslaunch -p "$PORT" droplet_sph droplet_sph.launch exit_at_end:=true \
    scene:="$PWD/$OUT/scene.yaml" output_dir:="$PWD/$OUT/node$r" ${NODE_ARGS:-} \
    $( [[ ${RECORD:-1} == 1 ]] && echo record:="$PWD/$OUT/node$r/run.bag" ) \
    > "$OUT/node$r.log" 2>&1 &
  LAUNCH=$!
  # The recorder's CPU time, read while it lives. Its pid is looked up once (a pgrep every
  # second took ~3% of a core, this script's own load on the run it measures); then one read
  # of /proc/PID/stat a second, without a fork but the sleep.
  cpu=0 pid=
  tck=$(getconf CLK_TCK)
  while kill -0 $LAUNCH 2>/dev/null; do
    if [[ -z $pid && ${RECORD:-1} == 1 ]]; then
      pid=$(pgrep -f "rosbag/record -O $PWD/$OUT/node$r/run.bag" | head -1 || true)
    fi
    if [[ -n $pid ]] && read -r stat 2>/dev/null < "/proc/$pid/stat"; then
      f=(${stat##*) })  # the fields after "(comm) ": state is f[0], utime f[11], stime f[12]
      cpu=$(( f[11] + f[12] ))
    fi
    sleep 1
  done
  cpu=$(/usr/bin/python3 -c "print($cpu / $tck)")
  wait $LAUNCH || echo "node_overhead: roslaunch round $r exited nonzero (see $OUT/node$r.log)"
  echo "$cpu" > "$OUT/node$r/recorder_cpu_s"
done
/usr/bin/python3 - "$OUT" "$ROUNDS" <<'PY'
import json, sys, os
out, rounds = sys.argv[1], int(sys.argv[2])
rows, cli = [], []
for r in range(1, rounds + 1):
    for kind in ("cli", "node"):
        s = json.load(open(f"{out}/{kind}{r}/summary.json"))
        rows.append((kind, r, s))
        if kind == "cli": cli.append(s["particle_steps_per_s"])
base = sum(cli) / len(cli)
print("| run | wall s | particle-steps/s | real-time factor | vs CLI mean | recorder CPU s |")
print("|---|---|---|---|---|---|")
for kind, r, s in rows:
    rec = open(f"{out}/{kind}{r}/recorder_cpu_s").read().strip() if kind == "node" else "-"
    print(f"| {kind} {r} | {s['wall_time_s']:.1f} | {s['particle_steps_per_s'] / 1e6:.3f} M | "
          f"{s['sim_time'] / s['wall_time_s']:.4f} | {s['particle_steps_per_s'] / base:.3f} | {rec} |")
PY
