#!/usr/bin/python3
"""Plot one particle frame of a run.h5: plot_frame.py run.h5 FRAME_INDEX out.png"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

path, index, out = sys.argv[1], sys.argv[2], sys.argv[3]
with h5py.File(path, "r") as f:
    g = f["frames"][index]
    x, y, phase, p = g["x"][:], g["y"][:], g["phase"][:], g["p"][:]
    t = g.attrs["time"]
colors = {0: "tab:blue", 1: "lightgray", 2: "black"}
fig, ax = plt.subplots(figsize=(8, 4.5))
for ph, c in colors.items():
    m = phase == ph
    ax.scatter(x[m], y[m], s=3, c=c, label=["liquid", "gas", "wall"][ph])
ax.set_aspect("equal")
ax.set_title(f"{path}  frame {index}  t = {t:.4g}")
ax.legend(loc="upper right", markerscale=4)
fig.savefig(out, dpi=110, bbox_inches="tight")
