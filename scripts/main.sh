#!/usr/bin/env bash
# The main job: install what is needed, build, run the default scene.
# Output goes to out/default/ (run.h5, run.xdmf, summary.json).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
OUT=${OUT:-out/default}
build/devel/lib/droplet_sph/droplet_sph_run config/scenes/default.yaml --out "$OUT" "$@"
echo "main: summary in $OUT/summary.json"
/usr/bin/python3 - "$OUT/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
def show(name):
    v, e = s.get(name), s.get(name + "_exact")
    if v is not None and e is not None:
        print("  %-22s %10.4f   target %10.4f   (%+.2f%%)" % (name, v, e, 100 * (v / e - 1)))
print("main: %s, %d particles, %d steps, %.0f s wall" % (s["scene"], s["particles"], s["steps"], s["wall_time_s"]))
for n in ("contact_angle_fit_deg", "spread_factor", "drop_height", "fit_radius", "pressure_jump"):
    show(n)
PY
