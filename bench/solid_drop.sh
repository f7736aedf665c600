#!/usr/bin/env bash
# A drop on a solid body against its exact shape: SCENE (a cap on a body:
# config/scenes/cylinder.yaml, config/scenes/wedge.yaml) relaxing to each theta_D of ANGLES
# (line-force closure, no gravity) at DX (default 0.5/30) to sim time END (default 10). One
# thread per run, JOBS at a time (bench/sweep.py; RESUME=1 keeps the runs a cut sweep
# finished). Then the table against the exact shape of the drop's own area (Analysis
# exactCylinderCap / exactWedgeCap): the fit angle, the height off the body, the wetted
# length (D/D0 = wetted / 0.5) and the arc's radius, means over the last 20%.
#   SCENE=config/scenes/wedge.yaml ANGLES="30 60" bash bench/solid_drop.sh [JOBS] [DX]
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${1:-$(nproc)}
DX=${2:-0.5/30}
END=${END:-10}
ANGLES=(${ANGLES:?give the angles})
NAME=$(basename "${SCENE:?give the scene}" .yaml)
OUT=bench/out/$NAME/${DX//\//_}_t$END
mkdir -p "$OUT"
BIN=$(bash bench/private_bin.sh "${OUT#bench/out/}")
join() { local IFS=,; echo "$*"; }
bash bench/study_sweep.sh "$BIN" "$OUT" "$JOBS" --scene "$SCENE" --name 'theta{wetting.theta_deg}' \
  --grid "wetting.theta_deg=$(join "${ANGLES[@]}")" --set resolution.dx="$DX" --set time.end="$END" \
  || echo "$NAME: some runs did not finish (see $OUT/theta*.log)"
/usr/bin/python3 - "$OUT" "${ANGLES[@]}" <<'PY'
import json, sys
out, angles = sys.argv[1], sys.argv[2:]
print("| theta_D | angle fit | error | angle from the base | height (exact) | error | wetted / D0 (exact) | error | radius (exact) | error | wall s |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for a in angles:
    s = json.load(open(f"{out}/theta{a}/summary.json"))
    fit, h, he, d, de, r, re = (s[k] for k in ("contact_angle_fit_deg", "drop_height", "drop_height_exact", "spread_factor",
                                               "spread_factor_exact", "fit_radius", "fit_radius_exact"))
    rad = f"{r:.3f} (straight) | - " if re is None or re > 1e6 else f"{r:.4f} ({re:.4f}) | {100 * (r / re - 1):+.1f}% "
    base = s.get("contact_angle_base_deg")
    base = "-" if base is None else f"{base:.2f}"
    fit = "- | -" if fit is None else f"{fit:.2f} | {fit - float(a):+.2f}"  # None: the circle misses the wall
    print(f"| {a} | {fit} | {base} | {h:.4f} ({he:.4f}) | {100 * (h / he - 1):+.1f}% | "
          f"{d:.4f} ({de:.4f}) | {100 * (d / de - 1):+.1f}% | {rad}| {s['wall_time_s']:.0f} |")
PY
