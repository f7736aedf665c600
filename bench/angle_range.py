#!/usr/bin/python3
"""Table of bench/angle_range.sh: angle_range.py OUT_DIR ANGLE ...

Per imposed theta_D: the circle-fit angle and D/D0 of summary.json (means over the last 20%
of the run) against the exact cap of the simulated liquid area, whether the drop still
touches the wall, and the wall-parallel force per unit length alpha cos(theta) that the
reached angle balances (Young), next to the alpha cos(theta_D) the method aims to apply."""
import json
import math
import os
import sys

out, angles = sys.argv[1], [int(a) for a in sys.argv[2:]]
print("| theta_D | angle fit | error | D/D0 (exact) | D/D0 error | cos(theta_D) | cos(angle reached) | wall s |")
print("|---|---|---|---|---|---|---|---|")
for theta in angles:
    path = os.path.join(out, "theta%d" % theta, "summary.json")
    if not os.path.exists(path):
        print("| %d | missing | | | | | | |" % theta)
        continue
    s = json.load(open(path))
    fit = s.get("contact_angle_fit_deg")
    if s["status"] != "finished" or fit is None or not math.isfinite(fit):
        why = s["status"] if s["status"] != "finished" else "off the wall (no contact line)"
        print("| %d | %s | | | | %.3f | | %.0f |" % (theta, why, math.cos(math.radians(theta)), s["wall_time_s"]))
        continue
    print("| %d | %.2f | %+.2f | %.4f (%.4f) | %+.1f%% | %.3f | %.3f | %.0f |" % (
        theta, fit, fit - theta, s["spread_factor"], s["spread_factor_exact"],
        100 * (s["spread_factor"] / s["spread_factor_exact"] - 1),
        math.cos(math.radians(theta)), math.cos(math.radians(fit)), s["wall_time_s"]))
