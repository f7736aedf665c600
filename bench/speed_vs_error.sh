#!/usr/bin/env bash
# Speed against error (not run in CI). Five cases at three resolutions each, with
# two kernel / h choices (quintic h = dx, support 3 dx; Wendland C2 h = 1.3 dx, support 2.6 dx),
# and a third series, the free-surface liquid (gas: none, quintic h = dx) on the
# four cases it can run (three_phase needs the gas):
#   rod        oscillating drop (rod.yaml), dx = 0.5/20, 0.5/30, 0.5/45: period vs inviscid 0.2945
#              (without the gas 0.2083: each against its own)
#   laplace    static drop (laplace.yaml), dx = 1/30, 1/40, 1/60: pressure jump vs alpha/R
#   relax60    corrected model (relax60.yaml), dx = 0.5/30, 0.5/45, 0.5/65: final angle vs 60,
#              D/D0 vs the exact cap
#   relax60_3p the same with three_phase (Young 60 degrees)
#   impact90   water impact at 90 degrees (impact_water.yaml), 35, 50, 70 across: max D/D0 vs
#              eq. 15 (the h* > delta branch: in 2D h* > delta, method.md 5)
# One thread per run, JOBS runs at a time (bench/sweep.py; RESUME=1 keeps the runs a cut
# sweep finished; default 2, the cores here: every run then has one
# core and shares the memory bus with one other, the same for all). About 9-12 minutes on 2 cores.
# Writes bench/speed_vs_error.csv and bench/speed_vs_error.png, prints the table for
# bench/RESULTS.md.
#   bash bench/speed_vs_error.sh [JOBS]
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${1:-2}
OUT=bench/out/speed_vs_error
mkdir -p "$OUT"
BIN=$(bash bench/private_bin.sh "${OUT#bench/out/}")
{
  for k in "quintic 1.0" "wendland_c2 1.3"; do
    set -- $k
    kern="resolution.kernel=$1 resolution.h_over_dx=$2"
    # Longest first, so that the two job slots stay busy to the end.
    for n in 65 45 30; do
      echo "relax60_$1_$n config/scenes/relax60.yaml resolution.dx=0.5/$n $kern"
      echo "relax60_3p_$1_$n config/scenes/relax60.yaml wetting.model=three_phase resolution.dx=0.5/$n $kern"
    done
    for n in 70 50 35; do
      echo "impact90_$1_$n config/scenes/impact_water.yaml wetting.theta_deg=90 time.end=1.4e-3 resolution.dx=1125e-6/$n $kern"
    done
    for n in 45 30 20; do echo "rod_$1_$n config/scenes/rod.yaml resolution.dx=0.5/$n $kern"; done
    for n in 60 40 30; do echo "laplace_$1_$n config/scenes/laplace.yaml resolution.dx=1/$n $kern"; done
  done
  fs="gas=none"
  for n in 65 45 30; do echo "relax60_freesurface_$n config/scenes/relax60.yaml resolution.dx=0.5/$n $fs"; done
  for n in 70 50 35; do
    echo "impact90_freesurface_$n config/scenes/impact_water.yaml wetting.theta_deg=90 time.end=1.4e-3 resolution.dx=1125e-6/$n $fs"
  done
  for n in 45 30 20; do echo "rod_freesurface_$n config/scenes/rod.yaml resolution.dx=0.5/$n $fs"; done
  for n in 60 40 30; do echo "laplace_freesurface_$n config/scenes/laplace.yaml resolution.dx=1/$n $fs"; done
} | bash bench/study_sweep.sh "$BIN" "$OUT" "$JOBS" --cases - --set output.frames=false \
  || echo "speed_vs_error: some runs did not finish (see $OUT/*.log)"
/usr/bin/python3 bench/speed_vs_error.py "$OUT"
