#!/usr/bin/env bash
# Drop impact (paper figs. 10-15; not run in CI):
#   - impact_water.yaml at constant theta_D = 50, 70, 90, 100, 110, 130, 145, 160, 175
#     degrees (paper fig. 14), 100 x 100 particles unless N is given;
#   - impact_glycerin.yaml with Kistler's law (paper figs. 11, 15).
# Then bench/impact_plots.py: max spread vs angle against both branches of eq. 15, D/D0
# and the dynamic angle vs dimensionless time, particle snapshots at maximum spread, and
# a table (markdown) on stdout.
# SET=KEY=VALUE adds one more override to every run (its own folder), e.g.
# SET=wetting.closure=line_force.
#   bash bench/impact_sweep.sh [JOBS] [N]
# One thread per run, JOBS runs at a time (bench/sweep.py, default: the number of cores;
# RESUME=1 keeps the runs a cut sweep finished). About 15 minutes of one core per water run
# at N = 100 (25 for the two wide ones) and 15 for the glycerin one.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${1:-$(nproc)}
N=${2:-100}
SET=${SET:-}
OUT=bench/out/impact_n$N${SET:+_${SET//[^A-Za-z0-9]/_}}
mkdir -p "$OUT"
BIN=$(bash bench/private_bin.sh "${OUT#bench/out/}")
{
  # Longest first. Each water run ends a little after the maximum spread seen at 50 x 50.
  for a in 50 70 90 100 110 130 145 160 175; do
    # Below 90 degrees the drop spreads to D/D0 ~ 4 and would reach the side wall of the
    # paper's 1125 um box: those runs get a box 1.5x wider (150 x 100 particles).
    extra=""
    (( a < 90 )) && extra="domain.xmax=1687.5e-6 time.end=1.5e-3"
    (( a >= 90 && a < 130 )) && extra="time.end=1.4e-3"
    (( a == 130 )) && extra="time.end=1.2e-3"
    (( a > 130 )) && extra="time.end=1.0e-3"
    echo "water_$a config/scenes/impact_water.yaml wetting.theta_deg=$a resolution.dx=1125e-6/$N $extra"
    (( a == 70 )) && echo "glycerin config/scenes/impact_glycerin.yaml time.end=6e-3"
  done
} | bash bench/study_sweep.sh "$BIN" "$OUT" "$JOBS" --cases - ${SET:+--set "$SET"} \
  || echo "impact_sweep: some runs did not finish (see $OUT/*.log)"
# With SET the plots go beside the runs, not over bench/'s (those are the default sweep's).
/usr/bin/python3 bench/impact_plots.py "$OUT" ${SET:+"$OUT"}
