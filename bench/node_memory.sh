#!/usr/bin/env bash
# Memory of a long node run (not in CI): droplet_sph_node on the default
# scene under its own master, reset and resumed each time a run finishes, for MINUTES
# (default 30); the node's resident set size sampled every 30 s to bench/out/node_memory/rss.csv.
# Prints the first, largest and last RSS and the number of runs.
#   bash bench/node_memory.sh [MINUTES]
set -euo pipefail
cd "$(dirname "$0")/.."
MINUTES=${1:-30}
OUT=bench/out/node_memory
rm -rf "$OUT" && mkdir -p "$OUT"
source bench/node_under_master.sh "$PWD/config/scenes/default.yaml"
sleep 5
echo "minute,rss_kib,runs" > "$OUT/rss.csv"
runs=1
end=$(( $(date +%s) + 60 * MINUTES ))
next=0
while (( $(date +%s) < end )); do
  if rostopic echo -n 1 /droplet_sph_node/status/state 2>/dev/null | grep -q finished; then
    rosservice call /droplet_sph_node/control "{command: reset}" > /dev/null
    rosservice call /droplet_sph_node/control "{command: resume}" > /dev/null
    runs=$((runs + 1))
  fi
  if (( $(date +%s) >= next )); then
    echo "$(( (MINUTES * 60 - end + $(date +%s)) / 60 )),$(ps -o rss= -p $NODE | tr -d ' '),$runs" >> "$OUT/rss.csv"
    next=$(( $(date +%s) + 30 ))
  fi
  sleep 2
done
/usr/bin/python3 - "$OUT/rss.csv" <<'PY'
import csv, sys
r = list(csv.DictReader(open(sys.argv[1])))
rss = [int(x["rss_kib"]) for x in r]
print("node_memory: %d samples over %s min, %s runs: RSS first %.1f MiB, max %.1f MiB, last %.1f MiB"
      % (len(r), r[-1]["minute"], r[-1]["runs"], rss[0] / 1024, max(rss) / 1024, rss[-1] / 1024))
PY
