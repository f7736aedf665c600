#!/usr/bin/env bash
# The CLI with theta_D = 15 degrees (outside the range the line-force closure reaches): the run
# must still succeed, and print the one-line note naming the value and the range.
set -u
run=$1; scene=$2; out=$3
rm -rf "$out"
"$run" "$scene" --out "$out" --end-time 0.001 --set wetting.theta_deg=15 2> "$out.stderr"
rc=$?
cat "$out.stderr"
[[ $rc == 0 ]] || { echo "expected exit code 0, got $rc"; exit 1; }
grep -qF "note: theta_D = 15 degrees is outside [30, 160]" "$out.stderr" || { echo "no angle-range note"; exit 1; }
echo "angle note printed"
