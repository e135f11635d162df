#!/usr/bin/env python3
"""Checks a recorded walk (walk_export CSV folder): the robot stayed up, both feet ended near their
planned final positions, and (optionally) no joint command stepped by more than a bound per tick.
Usage: check_walk.py DIR --final-tol M [--max-joint-step RAD] [--steps N] [--step-length M]
                     [--first-step-fraction F] [--max-tracking-rms RAD] [--max-tracking RAD]
Joint tracking: the command of tick k against the encoder at tick k+1 (the issue's measure), per joint.
Prints every measured number; exits 1 naming the check that failed."""
import argparse
import csv
import math
import os
import sys


def rows(run_dir, topic):
    with open(os.path.join(run_dir, topic.replace("/", ".") + ".csv")) as f:
        return list(csv.DictReader(f))


JOINTS = ["hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"]


def check_tracking(a):
    commanded = {int(r["stamp.tick"]): r for r in rows(a.dir, "walk/commander/joint_command")}
    measured = {int(r["stamp.tick"]): r for r in rows(a.dir, "walk/sensor/state")}
    pairs = [(commanded[k], measured[k + 1]) for k in sorted(commanded) if k + 1 in measured]
    failed = []
    for j in range(12):
        errors = [float(c["position[%d]" % j]) - float(m["joint_position[%d]" % j]) for c, m in pairs]
        rms = math.sqrt(sum(e * e for e in errors) / len(errors))
        worst = max(abs(e) for e in errors)
        name = ("r_" if j < 6 else "l_") + JOINTS[j % 6]
        print("tracking %-14s rms %.2f mrad, max %.2f mrad (%d ticks)" % (name, rms * 1e3, worst * 1e3, len(errors)))
        if a.max_tracking_rms is not None and rms > a.max_tracking_rms:
            failed.append("%s tracking rms %.4f > %.4f rad" % (name, rms, a.max_tracking_rms))
        if a.max_tracking is not None and worst > a.max_tracking:
            failed.append("%s tracking max %.4f > %.4f rad" % (name, worst, a.max_tracking))
    return failed


def main():
    p = argparse.ArgumentParser()
    p.add_argument("dir")
    p.add_argument("--final-tol", type=float, required=True)
    p.add_argument("--max-joint-step", type=float, default=None)
    p.add_argument("--steps", type=int, default=10)
    p.add_argument("--step-length", type=float, default=0.25)
    p.add_argument("--first-step-fraction", type=float, default=1.0)
    p.add_argument("--pelvis-band", type=float, nargs=2, default=(0.65, 0.80))
    p.add_argument("--max-tracking-rms", type=float, default=None)
    p.add_argument("--max-tracking", type=float, default=None)
    a = p.parse_args()
    failed = []

    truth = rows(a.dir, "walk/sim/ground_truth")
    z = [float(r["base_pose.position.z"]) for r in truth]
    print("ground truth samples %d, pelvis height min %.4f max %.4f m" % (len(z), min(z), max(z)))
    if len(truth) < 100 or not (a.pelvis_band[0] <= min(z) and max(z) <= a.pelvis_band[1]):
        failed.append("pelvis height band %s" % (a.pelvis_band,))

    # The planned final feet are the planner's last reference; the walk must also have been that long.
    planned = rows(a.dir, "walk/planner/reference")[-1]
    final_x = [float(planned["ankle_pose[%d].position.x" % foot]) for foot in (0, 1)]
    expected_x = a.step_length * (a.steps - 2 + a.first_step_fraction)  # last step: side by side
    print("planned final ankles x %.4f %.4f m (%d steps of %.3f m from standstill: %.4f m)" % (
        final_x[0], final_x[1], a.steps, a.step_length, expected_x))
    if any(abs(x - expected_x) > 1e-6 for x in final_x):
        failed.append("planned final feet are not where %d steps of %.3f m end" % (a.steps, a.step_length))
    last = truth[-1]
    for foot in (0, 1):
        ex = float(last["foot_pose[%d].position.x" % foot]) - final_x[foot]
        ey = float(last["foot_pose[%d].position.y" % foot]) - float(planned["ankle_pose[%d].position.y" % foot])
        err = math.hypot(ex, ey)
        print("foot %d final error %.4f m (x %.4f, y %.4f)" % (foot, err, ex, ey))
        if err > a.final_tol:
            failed.append("foot %d final position error %.4f > %.4f m" % (foot, err, a.final_tol))

    if a.max_joint_step is not None:
        commands = rows(a.dir, "walk/commander/joint_command")
        worst, worst_tick, prev, prev_tick, gaps = 0.0, None, None, None, 0
        for r in commands:
            q = [float(r["position[%d]" % j]) for j in range(12)]
            tick = int(r["stamp.tick"])
            if any(not math.isfinite(v) for v in q):
                failed.append("non-finite joint command at tick %s" % tick)
            if prev_tick is not None and tick == prev_tick:
                continue  # a re-sent answer to the same tick
            # A step is measured between consecutive ticks only: across a missing tick it would be two.
            if prev_tick is not None and tick != prev_tick + 1:
                gaps += 1
            elif prev is not None:
                step = max(abs(x - y) for x, y in zip(q, prev))
                if step > worst:
                    worst, worst_tick = step, tick
            prev, prev_tick = q, tick
        if gaps:
            failed.append("%d gaps in the recorded joint commands (a lockstep recording must be complete)" % gaps)
        print("joint commands %d, largest per-tick step %.5f rad at tick %s" % (len(commands), worst, worst_tick))
        if worst > a.max_joint_step:
            failed.append("joint command step %.5f > %.5f rad" % (worst, a.max_joint_step))

    if a.max_tracking_rms is not None or a.max_tracking is not None:
        failed += check_tracking(a)

    for f in failed:
        print("FAIL: " + f)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
