#!/usr/bin/env bash
# The CLI stopped by a signal mid-run: SIGINT and SIGTERM each end the loop after the step in
# progress, with exit code 128 + the signal, summary.json status "stopped" past step 0 and a
# readable run.h5 (a killed process would leave no summary).
#   check_stop.sh RUN SCENE OUT
set -u
run=$1; scene=$2; out=$3
for sig in INT TERM; do
  rm -rf "$out/$sig"
  "$run" "$scene" --out "$out/$sig" --threads 1 2> "$out.$sig.stderr" &
  pid=$!
  for _ in $(seq 100); do [[ -f $out/$sig/run.h5 ]] && break; sleep 0.1; done
  sleep 1
  kill -$sig $pid
  wait $pid
  rc=$?
  want=$((128 + $(kill -l $sig)))
  [[ $rc == "$want" ]] || { echo "SIG$sig: exit code $rc, expected $want"; cat "$out.$sig.stderr"; exit 1; }
  grep -q '"status": "stopped"' "$out/$sig/summary.json" || { echo "SIG$sig: summary.json lacks status stopped"; exit 1; }
  steps=$(sed -n 's/^  "steps": \([0-9]*\),$/\1/p' "$out/$sig/summary.json")
  (( steps > 0 )) || { echo "SIG$sig: summary at step '$steps'"; exit 1; }
  grep -q "stopped by signal" "$out.$sig.stderr" || { echo "SIG$sig: no stop message"; exit 1; }
  h5ls -r "$out/$sig/run.h5" | grep -q "/timeseries/time" || { echo "SIG$sig: run.h5 unreadable"; exit 1; }
  echo "SIG$sig: stopped at step $steps, exit code $rc, summary and run.h5 written"
done
