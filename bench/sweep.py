#!/usr/bin/env python3
"""Parameter sweeps of droplet_sph_run on Dask distributed (Debian's python3-distributed).

Each combination of the grid (`--grid key=v1,v2,...`, repeatable: a cross product; linked
keys `--grid k1:k2=a1:b1,a2:b2` set two keys together on one axis) and the
scenes (`--scene`, repeatable) is one task: a droplet_sph_run process with one thread, its
own output folder under OUT, the overrides as --set. Tasks run on a LocalCluster of
--workers single-threaded workers by default, or on the workers of an existing scheduler
(`--scheduler tcp://HOST:8786`; start them with `dask-scheduler` and `dask-worker
tcp://HOST:8786 --nthreads 1` on each machine, with the same checkout at the same path and
OUT on a shared file system). Finished runs (summary.json with status finished) are skipped,
so a cut sweep resumes where it stopped. Writes OUT/summary.csv (one row per run) and
OUT/summary.png (the first metric against the first grid key), with a progress line;
--fresh reruns everything (after a code change a finished folder is stale).

Runs that are not a grid come as a case list (`--cases FILE`, `-` for stdin): one run per
line, `NAME SCENE [KEY=VALUE ...]` in shell quoting (a value with spaces in quotes), run in
OUT/NAME, in the order given (put the longest first); --set adds to each. The bench/ shell
studies write such a list and hand it to this script.

    /usr/bin/python3 bench/sweep.py --out bench/out/sweep --scene config/scenes/relax60.yaml \\
        --grid wetting.theta_deg=45,60,90 --grid resolution.dx=0.5/30,0.5/45 [--workers 2]
        [--set KEY=VALUE ...] [--name 'theta{wetting.theta_deg}'] [--metric contact_angle_fit_deg]
    printf '%s\n' "n45 config/scenes/relax60.yaml resolution.dx=0.5/45" | \
        /usr/bin/python3 bench/sweep.py --out bench/out/sweep --cases -
"""
import argparse
import csv
import itertools
import json
import os
import re
import shlex
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RUNNER = os.path.join(ROOT, "devel", "lib", "droplet_sph", "droplet_sph_run")
METRICS = ("contact_angle_fit_deg", "contact_angle_fit_deg_exact", "spread_factor", "spread_factor_exact",
           "max_spread_factor", "period", "period_viscous_theory", "pressure_jump", "pressure_jump_exact")


def run_one(runner, scene, sets, out, fresh):
    """One task (runs on a worker): the CLI in its own folder; returns its summary row."""
    done = os.path.join(out, "summary.json")
    if os.path.exists(done) and not fresh:
        with open(done) as f:
            s = json.load(f)
        if s.get("status") == "finished":
            return dict(s, skipped=True)
    os.makedirs(out, exist_ok=True)
    if os.path.exists(done):  # stale (--fresh): gone before the run, so a cut sweep cannot resume on it
        os.remove(done)
    cmd = [runner, scene, "--out", out, "--threads", "1"]
    for kv in sets:
        cmd += ["--set", kv]
    with open(out + ".log", "w") as log:
        rc = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT, env=dict(os.environ, OMP_NUM_THREADS="1"))
    s = {}
    if os.path.exists(done):
        with open(done) as f:
            s = json.load(f)
    return dict(s, exit_code=rc, skipped=False)


def folder_name(template, scene, combo):
    if template:
        values = dict(combo, scene=os.path.splitext(os.path.basename(scene))[0])
        try:
            return re.sub(r"\{([^}]+)\}", lambda m: values[m.group(1)], template)
        except KeyError as e:
            sys.exit("sweep: --name %r names %s, not a grid key or {scene}" % (template, e))
    parts = [os.path.splitext(os.path.basename(scene))[0]] + ["%s_%s" % (k.split(".")[-1], v) for k, v in combo.items()]
    return re.sub(r"[^A-Za-z0-9_.=-]", "_", "__".join(parts))


def split_top(text, sep):
    """text split at each sep outside brackets and braces (a YAML value such as [0, -9.8])."""
    parts, depth, cur = [], 0, ""
    for ch in text:
        depth += ch in "[{" and 1 or ch in "]}" and -1 or 0
        if ch == sep and depth == 0:
            parts.append(cur)
            cur = ""
        else:
            cur += ch
    return parts + [cur]


def parse_grid(items):
    """--grid KEY=V1,V2,... or linked keys K1:K2=a1:b1,a2:b2 (one axis of the cross product
    whose runs set both keys together): a list of (keys, [value tuples])."""
    grid = []
    for g in items:
        key, _, values = g.partition("=")
        keys = key.split(":")
        tuples = [tuple(split_top(v, ":")) for v in split_top(values, ",")] if values else []
        if not key or not values or any(not k for k in keys) or any(len(t) != len(keys) for t in tuples):
            sys.exit("sweep: --grid %r: give KEY=V1,V2,... or K1:K2=A1:B1,A2:B2,..." % g)
        grid.append((keys, tuples))
    return grid


def parse_cases(path):
    """--cases: (name, scene, [KEY=VALUE ...]) per non-empty line, # starts a comment."""
    cases = []
    with (sys.stdin if path == "-" else open(path)) as f:
        for n, line in enumerate(f, 1):
            words = shlex.split(line, comments=True)
            if not words:
                continue
            if len(words) < 2 or any("=" not in w for w in words[2:]):
                sys.exit("sweep: --cases line %d %r: give NAME SCENE [KEY=VALUE ...]" % (n, line.strip()))
            cases.append((words[0], words[1], words[2:]))
    return cases


def grid_keys(grid):
    return [k for keys, _ in grid for k in keys]


def plot(rows, grid, metric, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    keys = grid_keys(grid)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    first, rest = keys[0], keys[1:]
    groups = {}
    for r in rows:
        if r.get(metric) in ("", None):
            continue
        label = ", ".join("%s=%s" % (k, r[k]) for k in rest) + (" " + r["scene"] if len({x["scene"] for x in rows}) > 1 else "")
        groups.setdefault(label, []).append((r[first], float(r[metric])))
    for label, pts in sorted(groups.items()):
        try:
            pts.sort(key=lambda p: float(eval(p[0], {}, {})))
            xs = [float(eval(p[0], {}, {})) for p in pts]
        except Exception:
            xs = [p[0] for p in pts]
        ax.plot(xs, [p[1] for p in pts], "o-", label=label or metric)
    ax.set_xlabel(first)
    ax.set_ylabel(metric)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=90)


def main():
    ap = argparse.ArgumentParser(description="A grid of droplet_sph_run overrides on Dask distributed.")
    ap.add_argument("--out", required=True)
    ap.add_argument("--scene", action="append", default=[])
    ap.add_argument("--cases", default="", help="a case list: NAME SCENE [KEY=VALUE ...] per line ('-': stdin)")
    ap.add_argument("--grid", action="append", default=[])
    ap.add_argument("--set", action="append", default=[], help="a fixed override for every run")
    ap.add_argument("--name", default="", help="folder name template, e.g. 'theta{wetting.theta_deg}'")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--scheduler", default="", help="tcp://HOST:8786 of a running dask scheduler")
    ap.add_argument("--metric", default="contact_angle_fit_deg", help="the metric plotted")
    ap.add_argument("--runner", default=RUNNER)
    ap.add_argument("--fresh", action="store_true", help="rerun finished runs too (after a code change)")
    a = ap.parse_args()
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError:
        sys.exit("sweep: needs Dask distributed: apt-get install python3-distributed")
    if not os.access(a.runner, os.X_OK):
        sys.exit("sweep: no runner at %s: build first (bash scripts/build.sh)" % a.runner)
    if a.workers < 1:
        sys.exit("sweep: --workers = %d: allowed 1 or more" % a.workers)
    if bool(a.scene) == bool(a.cases) or (a.cases and a.grid):
        sys.exit("sweep: give --scene (with --grid) or --cases, not both")
    grid = parse_grid(a.grid)
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    tasks = []
    for name, scene, sets in parse_cases(a.cases) if a.cases else []:
        if not re.fullmatch(r"[A-Za-z0-9_.=-]+", name):
            sys.exit("sweep: case name %r: letters, digits and _ . = - only" % name)
        tasks.append((os.path.abspath(scene), {}, list(a.set) + sets, os.path.join(out, name)))
    for scene in a.scene:
        for values in itertools.product(*[vals for _, vals in grid]):
            combo = {k: v for (keys, _), tup in zip(grid, values) for k, v in zip(keys, tup)}
            sets = list(a.set) + ["%s=%s" % kv for kv in combo.items()]
            tasks.append((os.path.abspath(scene), combo, sets, os.path.join(out, folder_name(a.name, scene, combo))))
    if len({t[3] for t in tasks}) != len(tasks):
        sys.exit("sweep: two runs have the same folder (--name %r or a case name twice)" % a.name)

    start = time.time()
    import logging

    logging.getLogger("distributed").setLevel(logging.ERROR)  # no heartbeat noise at shutdown
    cluster = None if a.scheduler else LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                                                    dashboard_address=None)
    client = Client(a.scheduler or cluster)
    workers = len(client.scheduler_info()["workers"])
    futures = {client.submit(run_one, a.runner, scene, sets, o, a.fresh, pure=False): (scene, combo, sets, o)
               for scene, combo, sets, o in tasks}
    rows, skipped, failed = [], 0, 0
    for n, fut in enumerate(as_completed(futures), 1):
        scene, combo, sets, o = futures[fut]
        s = fut.result()
        skipped += bool(s.get("skipped"))
        failed += s.get("status") != "finished"
        row = dict(scene=os.path.relpath(scene, ROOT), folder=os.path.relpath(o, out), status=s.get("status", "missing"),
                   wall_time_s=s.get("wall_time_s", ""), **combo)
        if a.cases:
            row["overrides"] = " ".join(sets)
        row.update({m: s.get(m, "") for m in METRICS})
        rows.append(row)
        bar = "#" * (30 * n // len(tasks))
        sys.stderr.write("\rsweep: [%-30s] %d/%d runs (%d skipped, %d failed), %.0f s" %
                         (bar, n, len(tasks), skipped, failed, time.time() - start))
    sys.stderr.write("\n")
    client.close()
    if cluster:
        cluster.close()
    rows.sort(key=lambda r: r["folder"])
    fields = ["scene", "folder", "status", "wall_time_s"] + grid_keys(grid) + (["overrides"] if a.cases else []) + list(METRICS)
    with open(os.path.join(out, "summary.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    if grid:
        plot(rows, grid, a.metric, os.path.join(out, "summary.png"))
    print("sweep: %d runs (%d skipped as finished, %d not finished) on %d workers in %.1f s; %s/summary.csv%s"
          % (len(tasks), skipped, failed, workers, time.time() - start, out, ", summary.png" if grid else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
