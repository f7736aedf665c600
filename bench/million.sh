#!/usr/bin/env bash
# A million particles with the whole model (not in CI): relax60 (two phases,
# surface tension, the corrected wetting model, a no-slip wall, a symmetry plane) at dx =
# 0.5/1000, 1,000,000 fluid particles. The CLI steps it STEPS times (default 10) on all cores:
# peak memory, bytes per particle and the time per step (the solver phases). Then the node
# runs it for NODE_S seconds (default 60) with its default ~max_cloud_points: its memory and
# steps, and the size of one published cloud (the decimated view; the run keeps all).
#   bash bench/million.sh [STEPS]
set -euo pipefail
cd "$(dirname "$0")/.."
STEPS=${1:-10}
NODE_S=${NODE_S:-60}
OUT=bench/out/million
rm -rf "$OUT" && mkdir -p "$OUT"
[[ -x devel/lib/droplet_sph/droplet_sph_node ]] || bash scripts/build.sh >&2
/usr/bin/python3 - "$OUT/scene.yaml" <<'PY'
import sys, yaml
s = yaml.safe_load(open("config/scenes/relax60.yaml"))
s["name"] = "relax60_1m"
s["resolution"]["dx"] = "0.5/1000"
s["time"] = {"dt": "adaptive", "end": 1.0}
s["output"] = {"interval": 1.0, "frames": False}
yaml.safe_dump(s, open(sys.argv[1], "w"), default_flow_style=None)
PY
# The CLI: STEPS steps of the adaptive dt (2.08e-7 here: the viscous limit 0.125 h^2 rho / mu at h = 5e-4).
devel/lib/droplet_sph/droplet_sph_run "$OUT/scene.yaml" --out "$OUT/cli" --end-time "$(/usr/bin/python3 -c "print($STEPS * 2.08e-7)")" \
  > "$OUT/cli.log" 2>&1
/usr/bin/python3 - "$OUT/cli/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
n = s["particles"] + s["wall_particles"]
step = sum(v for k, v in s["time_split_s"].items() if k != "diagnostics_output") / max(s["steps"], 1)
print("cli: %d particles (fluid %d), %d steps, peak RSS %.0f MiB = %.0f bytes per particle; %.3f s per step "
      "(solver phases) = %.2f M particle-steps/s; whole run %.1f s (set-up included)"
      % (n, s["particles"], s["steps"], s["peak_rss_mib"], s["peak_rss_mib"] * 2**20 / n, step,
         s["particles"] / step / 1e6, s["wall_time_s"]))
PY
source bench/node_under_master.sh "$PWD/$OUT/scene.yaml"
sleep "$NODE_S"
cloud=$(timeout 60 rostopic echo -n 1 --noarr /droplet_sph_node/particles 2>/dev/null | sed -n 's/^width: //p' | head -1)
steps=$(timeout 30 rostopic echo -n 1 /droplet_sph_node/status 2>/dev/null | sed -n 's/^step: //p' | head -1)
rss=$(ps -o rss= -p "$NODE" | tr -d ' ')
echo "node: after ${NODE_S} s: step ${steps:-?}, RSS $((rss / 1024)) MiB, one cloud of ${cloud:-?} points (~max_cloud_points 250000, images included)"
