#!/usr/bin/env python3
"""Plots of a droplet_sph recording (rosbag record of the node's topics) against sim time:
the contact angle (circle fit, local at each line, imposed theta_D and the hysteresis pair),
the spread factor D/D0, the contact-line speed, and the real-time factor (sim seconds per
wall second, from ~status); where sim time steps back (a reset, a new scene) a new line starts. Decodes the node's messages from the definitions stored in the
bag, so no workspace needs to be sourced. Prints a one-line summary per topic group.
    /usr/bin/python3 scripts/plot_bag.py RUN.bag [OUT.png] [--ns /droplet_sph]
OUT.png defaults to RUN.png beside the bag; --ns picks one node of a bag with several
(default: the first namespace with a contact_angle topic).
"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import rosbag  # noqa: E402


def read(bag_path, ns):
    bag = rosbag.Bag(bag_path)
    topics = bag.get_type_and_topic_info().topics
    if ns is None:
        found = sorted(t[: -len("/contact_angle")] for t in topics if t.endswith("/contact_angle"))
        if not found:
            sys.exit("plot_bag: %s has no */contact_angle topic (topics: %s)" % (bag_path, ", ".join(sorted(topics))))
        ns = found[0]
    series = {k: [] for k in ("angle", "spread", "status")}
    names = {ns + "/contact_angle": "angle", ns + "/spread_factor": "spread", ns + "/status": "status"}
    for topic, msg, _ in bag.read_messages(topics=list(names)):
        series[names[topic]].append(msg)
    bag.close()
    return ns, series


def column(msgs, field):
    """The field over the messages, with a NaN wherever sim time steps back (a reset or a new
    scene), so each run is its own line."""
    out, last = [], -math.inf
    for m in msgs:
        if m.sim_time < last:
            out.append(math.nan)
        last = m.sim_time
        out.append(getattr(m, field))
    return out


def resets(msgs):
    return sum(1 for a, b in zip(msgs, msgs[1:]) if b.sim_time < a.sim_time)


def main():
    ap = argparse.ArgumentParser(description="Plot a droplet_sph rosbag against sim time.")
    ap.add_argument("bag")
    ap.add_argument("out", nargs="?")
    ap.add_argument("--ns", default=None, help="the node's namespace, e.g. /droplet_sph")
    a = ap.parse_args()
    if not os.path.exists(a.bag):
        sys.exit("plot_bag: no such bag: %s" % a.bag)
    out = a.out or os.path.splitext(a.bag)[0] + ".png"
    ns, s = read(a.bag, a.ns)
    if not s["angle"]:
        sys.exit("plot_bag: no messages on %s/contact_angle in %s" % (ns, a.bag))

    fig, ax = plt.subplots(4, 1, figsize=(8, 11), sharex=True)
    t = column(s["angle"], "sim_time")
    for field, label, style in (("fit_deg", "circle fit", "-"), ("left_local_deg", "local, left line", ":"),
                                ("right_local_deg", "local, right line", "--"),
                                ("theta_d_deg", "imposed theta_D", "-"), ("theta_a_deg", "theta_a", "-."),
                                ("theta_r_deg", "theta_r", "-.")):
        y = column(s["angle"], field)
        if any(math.isfinite(v) for v in y):
            ax[0].plot(t, y, style, label=label)
    ax[0].set_ylabel("contact angle [deg]")
    ax[0].legend(fontsize=8)
    if s["spread"]:
        ts = column(s["spread"], "sim_time")
        ax[1].plot(ts, column(s["spread"], "spread_factor"))
        ax[2].plot(ts, column(s["spread"], "contact_line_speed"))
    ax[1].set_ylabel("D / D0")
    ax[2].set_ylabel("contact-line speed")
    ax[2].axhline(0, color="0.7", lw=0.5)
    if s["status"]:
        ax[3].plot(column(s["status"], "sim_time"), column(s["status"], "real_time_factor"))
    ax[3].set_ylabel("real-time factor")
    ax[3].set_xlabel("sim time")
    fig.suptitle("%s: %s" % (os.path.basename(a.bag), ns))
    fig.tight_layout()
    fig.savefig(out, dpi=90)

    last = s["angle"][-1]
    print("plot_bag: %s (%s): %d contact_angle, %d spread_factor, %d status messages, %d runs, last at sim time %.4g"
          % (out, ns, len(s["angle"]), len(s["spread"]), len(s["status"]), resets(s["angle"]) + 1,
             s["angle"][-1].sim_time))
    print("plot_bag: last angle fit %.2f deg, imposed %.2f deg; last D/D0 %s" % (
        last.fit_deg, last.theta_d_deg, "%.4f" % s["spread"][-1].spread_factor if s["spread"] else "none"))


if __name__ == "__main__":
    main()
