#!/usr/bin/python3
"""The wetted base of a drop on the floor (y = 0, as in the impact scenes) from a run's
particle frames, bridging gaps in its first layer: D/D0 = x_edge / R for a half drop at a
symmetry plane x = 0.

  base_extent.py RUN_DIR DX R [GAP_DX]

x_edge is the farthest liquid particle of the first layer (height < DX above the floor)
reached from the plane through gaps of at most GAP_DX particle spacings (default 3, one
kernel support at h = dx). The summary's spread_factor is the longest run between the
contact lines the solver finds; a free-surface liquid's first layer is ragged (particles
0.25-1.25 dx up), so that run breaks at gaps a bridged one crosses (bench/RESULTS.md,
free-surface liquid). Prints the maximum over the frames, when, and the last frame's value.
"""
import sys

import h5py
import numpy as np

run, dx, radius = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
gap = (float(sys.argv[4]) if len(sys.argv) > 4 else 3.0) * dx
with h5py.File(f"{run}/run.h5", "r") as f:
    frames = f["frames"]
    series = []
    for key in sorted(frames.keys(), key=int):
        g = frames[key]
        phase, x, y = g["phase"][:], g["x"][:], g["y"][:]
        layer = np.sort(x[(phase == 0) & (y < dx)])
        edge = 0.0
        for xv in layer:  # ascending
            if xv - edge > gap:
                break
            edge = xv
        series.append((g.attrs["time"], edge / radius))
t, d = np.array(series).T
k = int(np.argmax(d))
print(f"{run}: max D/D0 {d[k]:.3f} at t = {t[k]:.4g} (gaps up to {gap / dx:g} dx bridged, "
      f"{len(t)} frames); last frame {d[-1]:.3f} at t = {t[-1]:.4g}")
