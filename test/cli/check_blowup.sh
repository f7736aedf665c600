#!/usr/bin/env bash
# The CLI on a blowing-up scene: exit code 3, a one-line reason naming the step and the
# particle, summary.json with status "failed", and a run.h5 that is still readable.
set -u
run=$1; scene=$2; out=$3
rm -rf "$out"
"$run" "$scene" --out "$out" 2> "$out.stderr"
rc=$?
cat "$out.stderr"
[[ $rc == 3 ]] || { echo "expected exit code 3, got $rc"; exit 1; }
grep -Eq "blow-up at step .* particle .* (left the domain|has a non-finite)" "$out.stderr" || { echo "no blow-up reason"; exit 1; }
grep -q '"status": "failed"' "$out/summary.json" || { echo "summary.json lacks status failed"; exit 1; }
h5ls -r "$out/run.h5" | grep -q "/timeseries/time" || { echo "run.h5 unreadable or empty"; exit 1; }
h5ls -r "$out/run.h5" | grep -q "/frames/0/x" || { echo "run.h5 has no frame"; exit 1; }
echo "blow-up handled"
