#!/usr/bin/env bash
# Checkpoint/restart is bit-identical: run A uninterrupted; run B with periodic
# checkpoints, killed with SIGKILL once its first checkpoint exists; run C restarted from
# that checkpoint (with another thread count). The final frames of A and C must be equal
# to the last bit, field by field. By default the scene is the coarse water impact under
# Kistler's law, so the wetting state (theta_D, the speed filter) must survive the restart
# too; `CHECKPOINT_EVERY` and further arguments (the run options) give another case, e.g. the
# hysteresis cap, whose pinning anchors must survive as well.
set -u
run=$1; scene=$2; out=$3
shift 3
rm -rf "$out" && mkdir -p "$out"
opts=(--set resolution.dx=1125e-6/30 --set wetting.angle_law=kistler --set wetting.theta_e_deg=80
      --set wetting.speed_window=3e-5 --set output.frame_interval=1e-4 --end-time 3e-4)
(( $# > 0 )) && opts=("$@")
every=${CHECKPOINT_EVERY:-1e-4}
"$run" "$scene" --out "$out/A" "${opts[@]}" --threads 1 2> "$out/A.log" || { cat "$out/A.log"; exit 1; }
"$run" "$scene" --out "$out/B" "${opts[@]}" --threads 1 --checkpoint-every "$every" 2> "$out/B.log" &
pid=$!
for _ in $(seq 600); do
  [[ -f $out/B/checkpoint.h5 ]] && break
  sleep 0.1
done
kill -9 $pid 2> /dev/null
wait $pid 2> /dev/null
[[ -f $out/B/checkpoint.h5 ]] || { echo "no checkpoint written"; cat "$out/B.log"; exit 1; }
[[ -f $out/B/checkpoint.h5.tmp ]] && echo "note: a half-written .tmp was left (the real file is intact)"
"$run" --restart "$out/B/checkpoint.h5" --out "$out/C" --threads 2 2> "$out/C.log" || { cat "$out/C.log"; exit 1; }
grep "restarted from" "$out/C.log"
/usr/bin/python3 - "$out/A/run.h5" "$out/C/run.h5" <<'PY'
import sys
import h5py
import numpy as np
a, c = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
last = lambda f: f["frames"][max(f["frames"].keys(), key=int)]
fa, fc = last(a), last(c)
ok = fa.attrs["time"] == fc.attrs["time"]
print("final time A %r, C %r" % (fa.attrs["time"], fc.attrs["time"]))
for name in ("x", "y", "vx", "vy", "p", "rho", "phase", "id"):
    same = np.array_equal(fa[name][:], fc[name][:])
    print("%-5s %s" % (name, "bit-identical" if same else "DIFFERS (max |diff| %g)" % np.max(np.abs(fa[name][:] - fc[name][:]))))
    ok &= same
ta, tc = a["timeseries"], c["timeseries"]
for name in ("theta_d_deg", "contact_line_speed", "spread_factor"):
    same = np.array_equal(ta[name][-1:], tc[name][-1:], equal_nan=True)
    print("%-20s last row %s" % (name, "bit-identical" if same else "DIFFERS"))
    ok &= same
sys.exit(0 if ok else 1)
PY
