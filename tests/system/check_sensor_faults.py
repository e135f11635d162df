#!/usr/bin/env python3
"""Checks a recorded walk with injected sensor faults (walk_export CSV folder): the robot did not fall
(or, with --not-before-s T, not before T s: the healthy stack's own fall on the same course), the planned
steps were walked, and each layer reported what it should in its status.
Usage: check_sensor_faults.py DIR [--not-before-s T] [--reports NODE TEXT]... [--quiet NODE]...
--reports: some walk/node/status message of NODE contains TEXT and its fault counter rose;
--shows: some status message of NODE contains TEXT; --quiet: NODE reported no fault while the robot was
up (until its fall, if it fell: a robot on the ground is past what the monitors judge, and the IMU's
check of orientation against the gyro trips in the tumble). Prints what it measured; exits 1 naming what
failed."""
import argparse
import csv
import json
import os
import subprocess
import sys


def fall_log_time_ns(csv_dir, fell_at_s):
    """The recording's log time of the ground-truth sample at the fall (status rows carry no sim time)."""
    with open(os.path.join(csv_dir, "walk.sim.ground_truth.csv")) as f:
        for row in csv.DictReader(f):
            if float(row["stamp.time_s"]) >= fell_at_s:
                return int(row["log_time_ns"])
    return None


def main():
    p = argparse.ArgumentParser()
    p.add_argument("dir")
    p.add_argument("--not-before-s", type=float, default=None)
    p.add_argument("--reports", nargs=2, action="append", default=[], metavar=("NODE", "TEXT"))
    p.add_argument("--quiet", action="append", default=[], metavar="NODE")
    p.add_argument("--shows", nargs=2, action="append", default=[], metavar=("NODE", "TEXT"))
    a = p.parse_args()
    failed = []
    metrics = json.loads(subprocess.check_output(
        [sys.executable, os.path.join(os.path.dirname(__file__), "../../scripts/walk_metrics.py"), a.dir, "--json"]))
    print("fell %s at %s s, steps %d, final feet %s m" % (
        metrics["fell"], metrics["fell_at_s"], metrics["steps_completed"],
        ["%.3f" % e for e in (metrics["final_feet_error_m"] or [])]))
    if a.not_before_s is None and metrics["fell"]:
        failed.append("the robot fell at %s s" % metrics["fell_at_s"])
    if a.not_before_s is not None and metrics["fell"] and metrics["fell_at_s"] < a.not_before_s:
        failed.append("the robot fell at %s s, before %.2f s" % (metrics["fell_at_s"], a.not_before_s))
    if a.not_before_s is None and metrics["steps_completed"] < 10:
        failed.append("only %d of 10 steps" % metrics["steps_completed"])
    messages, faults, faults_while_up = {}, {}, {}
    fall_log_ns = fall_log_time_ns(a.dir, metrics["fell_at_s"]) if metrics["fell"] else None
    with open(os.path.join(a.dir, "walk.node.status.csv")) as f:
        for row in csv.DictReader(f):
            messages.setdefault(row["name"], set()).add(row["message"])
            faults[row["name"]] = max(faults.get(row["name"], 0), int(row["faults"]))
            if fall_log_ns is None or int(row["log_time_ns"]) <= fall_log_ns:
                faults_while_up[row["name"]] = max(faults_while_up.get(row["name"], 0), int(row["faults"]))
    for node, text in a.reports:
        seen = sorted(m for m in messages.get(node, ()) if text in m)
        print("%s: faults %d, %s" % (node, faults.get(node, 0), seen[:2] if seen else "no message with '%s'" % text))
        if not seen or faults.get(node, 0) < 1:
            failed.append("%s did not report '%s'" % (node, text))
    for node, text in a.shows:
        seen = sorted(m for m in messages.get(node, ()) if text in m)
        print("%s: %s" % (node, seen[:1] if seen else "no message with '%s'" % text))
        if not seen:
            failed.append("%s did not show '%s'" % (node, text))
    for node in a.quiet:
        print("%s: faults %d (%d while up)" % (node, faults.get(node, 0), faults_while_up.get(node, 0)))
        if faults_while_up.get(node, 0) != 0:
            failed.append("%s reported a fault: %s" % (node, sorted(messages.get(node, ()))))
    for f in failed:
        print("FAILED: " + f)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
