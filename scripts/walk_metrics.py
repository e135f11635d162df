#!/usr/bin/env python3
"""Evaluation of a recorded walk from its walk_export CSV folder, judged from the simulator's ground
truth (which no controller reads): touchdowns (first contact of a foot vs its planned touchdown, peak
contact force in the 50 ms after first contact over body weight, impulse), joint tracking (command of
tick k vs encoder at tick k+1), torso pitch and roll RMS, final feet vs plan, and whether it fell.

usage: walk_metrics.py CSV_DIR [--urdf config/robot/surena_v.urdf] [--json]
The robot's weight comes from the URDF's masses, the plan from the recorded planner reference."""
import argparse
import csv
import json
import math
import os
import xml.etree.ElementTree as ET

GRAVITY = 9.81
CONTACT_N = 1.0         # ground-truth contact force above this: the foot touches
AIRBORNE_S = 0.2        # a touchdown follows at least this long without contact
WINDOW_S = 0.05         # the impact window after first contact
FELL_PELVIS_Z_M = 0.5   # pelvis below this: the robot fell
SUPPORT_BOTH, SUPPORT_RIGHT, SUPPORT_LEFT = 0, 1, 2
PHASE_FINISHED = 4      # interfaces/idl/walk_msgs.idl


def ankle_to_sole_m(urdf_path):
    """Depth of the sole frame below the ankle, from the URDF (joint of the r_sole frame)."""
    for joint in ET.parse(urdf_path).getroot().iter("joint"):
        if joint.find("child") is not None and joint.find("child").get("link") == "r_sole":
            return -float(joint.find("origin").get("xyz").split()[2])
    raise ValueError(urdf_path + ": no joint with child link r_sole")


def rows(run_dir, topic):
    path = os.path.join(run_dir, topic.replace("/", ".") + ".csv")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def weight_n(urdf_path):
    masses = [float(m.get("value")) for m in ET.parse(urdf_path).getroot().iter("mass")]
    return sum(masses) * GRAVITY


def pitch_roll(r, prefix):
    w, x, y, z = (float(r[prefix + ".orientation." + k]) for k in "wxyz")
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    return pitch, roll


def planned_touchdowns(reference):
    """foot -> [time_s]: the planned end of the foot's swing (single support on the other foot -> double)."""
    out = {0: [], 1: []}
    for prev, r in zip(reference, reference[1:]):
        before, now = int(prev["support"]), int(r["support"])
        if now == SUPPORT_BOTH and before == SUPPORT_LEFT:
            out[0].append(float(r["stamp.time_s"]))
        elif now == SUPPORT_BOTH and before == SUPPORT_RIGHT:
            out[1].append(float(r["stamp.time_s"]))
    return out


def touchdowns(truth, foot, weight):
    """[(time_s, peak over weight, impulse N s)] of each ground-truth first contact after a swing."""
    t = [float(r["stamp.time_s"]) for r in truth]
    fz = [float(r["contact_wrench[%d].force.z" % foot]) for r in truth]
    # The impact's peak is the largest force over the tick's physics steps: it lasts a few milliseconds, so
    # the tick's last step (contact_wrench) samples it at whatever phase it happens to be in. Recordings from
    # before the simulator published the peak fall back to that sample.
    peak_key = "contact_force_peak_n[%d]" % foot
    peak = [float(r[peak_key]) for r in truth] if truth and peak_key in truth[0] else fz
    events, airborne_since = [], None
    for i, f in enumerate(peak):
        if f <= CONTACT_N:
            airborne_since = t[i] if airborne_since is None else airborne_since
            continue
        if airborne_since is not None and t[i] - airborne_since >= AIRBORNE_S:
            window = [j for j in range(i, len(fz)) if t[j] - t[i] < WINDOW_S]
            impulse = sum(fz[j] for j in window) * (t[1] - t[0] if len(t) > 1 else 0.0)
            events.append((t[i], max(peak[j] for j in window) / weight, impulse))
        airborne_since = None
    return events


def tracking(commands, sensors):
    by_tick = {int(r["stamp.tick"]): r for r in sensors}
    pairs = [(c, by_tick[int(c["stamp.tick"]) + 1]) for c in commands if int(c["stamp.tick"]) + 1 in by_tick]
    out = []
    for j in range(12):
        e = [float(c["position[%d]" % j]) - float(s["joint_position[%d]" % j]) for c, s in pairs]
        out.append((math.sqrt(sum(x * x for x in e) / len(e)) if e else float("nan"), max(map(abs, e), default=float("nan"))))
    return out


def evaluate(run_dir, urdf):
    sole_depth_m = ankle_to_sole_m(urdf)
    weight = weight_n(urdf)
    truth = rows(run_dir, "walk/sim/ground_truth")
    reference = rows(run_dir, "walk/planner/reference")
    z = [float(r["base_pose.position.z"]) for r in truth]
    fell_at = next((float(r["stamp.time_s"]) for r in truth if float(r["base_pose.position.z"]) < FELL_PELVIS_Z_M), None)
    planned = planned_touchdowns(reference)
    ref_by_time = {round(float(r["stamp.time_s"]), 6): r for r in reference}
    events, timing, early_heights = [], [], []
    for foot in (0, 1):
        for t_contact, peak, impulse in touchdowns(truth, foot, weight):
            events.append({"foot": foot, "time_s": t_contact, "peak_over_weight": peak, "impulse_50ms_Ns": impulse})
            ref = ref_by_time.get(round(t_contact, 6))
            if ref is not None:  # how high the plan still had the sole when it touched (> 0: early)
                early_heights.append(float(ref["ankle_pose[%d].position.z" % foot]) - sole_depth_m)
            nearest = min(planned[foot], key=lambda tp: abs(tp - t_contact), default=None)
            if nearest is not None and abs(nearest - t_contact) < 0.3:
                timing.append(t_contact - nearest)
    # Torso angles while walking: after a fall they measure only how the robot lies.
    angles = [pitch_roll(r, "base_pose") for r in truth if fell_at is None or float(r["stamp.time_s"]) < fell_at]
    rms = lambda v: math.sqrt(sum(x * x for x in v) / len(v)) if v else float("nan")
    final_error = []
    if truth and reference:
        for foot in (0, 1):
            dx = float(truth[-1]["foot_pose[%d].position.x" % foot]) - float(reference[-1]["ankle_pose[%d].position.x" % foot])
            dy = float(truth[-1]["foot_pose[%d].position.y" % foot]) - float(reference[-1]["ankle_pose[%d].position.y" % foot])
            final_error.append(math.hypot(dx, dy))
    planned_com = {int(r["stamp.tick"]): r for r in reference}
    com_err = [math.hypot(float(r["com.x"]) - float(planned_com[k]["com.x"]), float(r["com.y"]) - float(planned_com[k]["com.y"]))
               for r in truth for k in [int(r["stamp.tick"])] if k in planned_com]
    peaks = [e["peak_over_weight"] for e in events]
    track = tracking(rows(run_dir, "walk/commander/joint_command"), rows(run_dir, "walk/sensor/state"))
    x = [float(r["base_pose.position.x"]) for r in truth]
    return {
        "weight_n": weight,
        "fell": fell_at is not None, "fell_at_s": fell_at,
        "distance_walked_m": (x[-1] - x[0]) if x else 0.0,
        "steps_completed": max((int(r["step_index"]) for r in reference), default=0),
        "plan_finished": bool(reference) and int(reference[-1]["phase"]) == PHASE_FINISHED,
        "min_pelvis_height_m": min(z) if z else float("nan"),
        "touchdowns": len(events),
        "peak_touchdown_force_over_weight_mean": sum(peaks) / len(peaks) if peaks else float("nan"),
        "peak_touchdown_force_over_weight_max": max(peaks, default=float("nan")),
        "impulse_50ms_Ns_mean": sum(e["impulse_50ms_Ns"] for e in events) / len(events) if events else float("nan"),
        "planned_sole_height_at_contact_m_mean": sum(early_heights) / len(early_heights) if early_heights else float("nan"),
        "planned_sole_height_at_contact_m_max": max(early_heights, default=float("nan")),
        "touchdown_timing_error_s_mean": sum(timing) / len(timing) if timing else float("nan"),
        "touchdown_timing_error_s_min": min(timing, default=float("nan")),
        "touchdown_timing_error_s_max": max(timing, default=float("nan")),
        "com_rms_m": rms(com_err),
        "torso_pitch_rms_rad": rms([p for p, _ in angles]),
        "torso_roll_rms_rad": rms([r for _, r in angles]),
        "joint_tracking_rms_rad_max": max((r for r, _ in track), default=float("nan")),
        "joint_tracking_max_rad": max((m for _, m in track), default=float("nan")),
        "final_feet_error_m": final_error,
        "events": events,
    }


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("dir")
    p.add_argument("--urdf", default="config/robot/surena_v.urdf")
    p.add_argument("--json", action="store_true", help="print the whole result as JSON")
    a = p.parse_args()
    m = evaluate(a.dir, a.urdf)
    if a.json:
        print(json.dumps(m, indent=1))
        return
    for key, value in m.items():
        if key != "events":
            print("%-40s %s" % (key, value))


if __name__ == "__main__":
    main()
