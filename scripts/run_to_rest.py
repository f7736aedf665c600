#!/usr/bin/env python3
"""The common loop of a droplet_sph_node client, in rospy: load a scene, set theta_D, run it
from t = 0 to its end (its end time or, with time.rest and the node's ~output_dir, rest) and
read the final contact angle and spread factor.

  rosrun droplet_sph run_to_rest.py [--ns /droplet_sph] [--scene PATH] [--theta DEG] [--timeout S]

Prints one line, "run_to_rest: finished at t = T: circle fit A deg (theta_D B), D/D0 C", and
exits 0 when the run finished, 1 when it failed, was refused or timed out.
"""
import argparse
import math
import os
import sys
import threading

import rospy
from droplet_sph.msg import ContactAngle, SolverStatus, SpreadFactor
from droplet_sph.srv import Control, LoadScene, SetContactAngle


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ns", default="/droplet_sph", help="the node's name (default /droplet_sph)")
    ap.add_argument("--scene", help="a scene file, inside the node's ~data_root (default: the node's scene)")
    ap.add_argument("--theta", type=float, help="theta_D in degrees, (0, 180) (default: the scene's)")
    ap.add_argument("--timeout", type=float, default=600.0, help="wall seconds to wait for the end (600)")
    args = ap.parse_args(rospy.myargv()[1:])
    rospy.init_node("run_to_rest", anonymous=True, disable_signals=False)
    ns = args.ns.rstrip("/")

    latest = {}
    changed = threading.Condition()

    def keep(key):
        def store(msg):
            with changed:
                latest[key] = msg
                changed.notify_all()
        return store

    rospy.Subscriber(ns + "/status", SolverStatus, keep("status"))
    rospy.Subscriber(ns + "/contact_angle", ContactAngle, keep("angle"))
    rospy.Subscriber(ns + "/spread_factor", SpreadFactor, keep("spread"))
    for name in ("load_scene", "set_contact_angle", "control"):
        rospy.wait_for_service(ns + "/" + name, timeout=30.0)

    def refused(what, reply):
        print("run_to_rest: %s refused: %s" % (what, reply.message))
        return 1

    if args.scene:
        reply = rospy.ServiceProxy(ns + "/load_scene", LoadScene)(path=os.path.abspath(args.scene), yaml="")
        if not reply.success:
            return refused("load_scene", reply)
    if args.theta is not None:  # the angle becomes the scene's: the reset below keeps it
        reply = rospy.ServiceProxy(ns + "/set_contact_angle", SetContactAngle)(theta_deg=args.theta, mode="static")
        if not reply.success:
            return refused("set_contact_angle", reply)
    control = rospy.ServiceProxy(ns + "/control", Control)
    for command in ("reset", "start"):  # from t = 0, running
        reply = control(command=command, steps=0)
        if not reply.success:
            return refused(command, reply)

    def ended():
        s = latest.get("status")
        return s is not None and s.state in ("finished", "failed") and s.step > 0

    with changed:
        ok = changed.wait_for(lambda: ended() or rospy.is_shutdown(), timeout=args.timeout)
        status, angle, spread = latest.get("status"), latest.get("angle"), latest.get("spread")
    if not ok or status is None or not ended():
        print("run_to_rest: no end within %g s (state %s)" % (args.timeout, status.state if status else "unknown"))
        return 1
    if status.state == "failed":
        print("run_to_rest: failed at t = %g: %s" % (status.sim_time, status.last_error))
        return 1
    fit = angle.fit_deg if angle else math.nan
    theta = angle.theta_d_deg if angle else math.nan
    d = spread.spread_factor if spread else math.nan
    print("run_to_rest: finished at t = %g: circle fit %.2f deg (theta_D %g), D/D0 %.4f" % (status.sim_time, fit, theta, d))
    return 0


if __name__ == "__main__":
    sys.exit(main())
