#!/usr/bin/env bash
# Throughput of two commits side by side (not in CI): config/scenes/relax60.yaml (0.5/65, the
# full two-phase corrected model) to sim time END (default 0.5) with each build, ROUNDS times
# (default 3), at 2 threads and at 1; the build that runs first alternates from round to round
# (odd rounds the base first, even rounds the head first). Both commits are built the same way,
# core-only (Release), each in its own git worktree, $TMPDIR/droplet_sph_bench_COMMIT (kept for
# the next call; outside the checkout, where rospack would find a second package): the head is
# the commit HEAD names, never what devel/ holds, so uncommitted changes are not timed - commit
# them first. Per run: the solver's particle-steps/s (fluid particles x steps over the solver
# phases of summary.json's time split: set-up and output left out); then the medians, the
# speed-up and each build's 1 -> 2 thread scaling, with the machine's lscpu model name.
#   bash bench/throughput_ab.sh [BASE_COMMIT] [ROUNDS] [HEAD_COMMIT]
set -euo pipefail
cd "$(dirname "$0")/.."
BASE=$(git rev-parse --short "${1:-d7de164}")
ROUNDS=${2:-3}
HEAD=$(git rev-parse --short "${3:-HEAD}")
END=${END:-0.5}
OUT=bench/out/throughput_ab
rm -rf "$OUT" && mkdir -p "$OUT"
[[ -z $(git status --porcelain --untracked-files=no) ]] || echo "throughput_ab: the working tree has uncommitted changes; timing the commits $BASE and $HEAD" >&2
build_commit() {  # COMMIT -> the path of its droplet_sph_run
  local wt=${TMPDIR:-/tmp}/droplet_sph_bench_$1
  if [[ ! -x $wt/build/devel/lib/droplet_sph/droplet_sph_run ]]; then
    [[ -d $wt ]] || git worktree add -f --detach "$wt" "$1" > /dev/null
    cmake -S "$wt" -B "$wt/build" -DCMAKE_BUILD_TYPE=Release -DDROPLET_SPH_WITH_ROS=OFF -DDROPLET_SPH_BUILD_BENCH=OFF \
      > "$OUT/$1_cmake.log" 2>&1 || { cat "$OUT/$1_cmake.log" >&2; exit 1; }
    cmake --build "$wt/build" -j "$(nproc)" --target droplet_sph_run > "$OUT/$1_build.log" 2>&1 \
      || { tail -20 "$OUT/$1_build.log" >&2; exit 1; }
  fi
  echo "$wt/build/devel/lib/droplet_sph/droplet_sph_run"
}
base_bin=$(build_commit "$BASE")
head_bin=$(build_commit "$HEAD")
declare -A BIN=([base]=$base_bin [head]=$head_bin)
for r in $(seq 1 "$ROUNDS"); do
  order=(base head)
  (( r % 2 )) || order=(head base)
  for t in 2 1; do
    for b in "${order[@]}"; do
      "${BIN[$b]}" config/scenes/relax60.yaml --out "$OUT/${b}_t${t}_$r" --threads "$t" --end-time "$END" > "$OUT/${b}_t${t}_$r.log" 2>&1
    done
  done
done
/usr/bin/python3 - "$OUT" "$ROUNDS" "$BASE" "$HEAD" "$(lscpu | sed -n 's/^Model name: *//p')" <<'PY'
import json, statistics, sys
out, rounds, base, head, cpu = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5]
def rate(name):
    s = json.load(open(f"{out}/{name}/summary.json"))
    solver = sum(v for k, v in s["time_split_s"].items() if k != "diagnostics_output")
    return s["particles"] * s["steps"] / solver, s
med = {}
print(f"machine: {cpu}; relax60 0.5/65; {base} (base) against {head} (head); odd rounds the base first, even rounds the head")
print("| threads | build | M particle-steps/s per round | median |")
print("|---|---|---|---|")
for t in (2, 1):
    for b in ("base", "head"):
        rs = [rate(f"{b}_t{t}_{r}")[0] / 1e6 for r in range(1, rounds + 1)]
        med[b, t] = statistics.median(rs)
        print(f"| {t} | {b} | {', '.join(f'{x:.2f}' for x in rs)} | {med[b, t]:.2f} |")
print(f"speed-up head / base: {med['head', 2] / med['base', 2]:.2f}x at 2 threads, {med['head', 1] / med['base', 1]:.2f}x at 1")
print(f"scaling 1 -> 2 threads: base {med['base', 2] / med['base', 1]:.2f}x, head {med['head', 2] / med['head', 1]:.2f}x")
a, b = rate(f"base_t2_1")[1], rate(f"head_t2_1")[1]
for k in ("contact_angle_fit_deg", "spread_factor"):
    print(f"{k}: base {a.get(k)}, head {b.get(k)}")
PY
