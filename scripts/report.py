#!/usr/bin/env python3
"""Report of the demo's experiments: figures (PNG) and report.md with numbers.

Reads the per-topic CSV exports (walk_export) of each run in RUN_DIR:
  walk_bump_off, walk_bump_on          (paper Figs. 7-8: sole forces, foot distance from ground)
  wedges_ankle_on, wedges_ankle_off    (paper Figs. 9-10: ankle controller output and foot angle)
Forces and distances are what the robot measures (walk/sensor/state); the foot angles and final
positions come from the simulator's ground truth, which no controller reads.
"""
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import walk_metrics  # noqa: E402

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

URDF = "config/robot/surena_v.urdf"
CAMPAIGN = "courses_demo"  # scripts/demo's 20-course campaign (results/courses is the full one's default)
WEIGHT_N = walk_metrics.weight_n(URDF)  # from the URDF's masses, not a constant
TRAVEL_M = 0.02
FEET = ("right", "left")
CONDITIONS = {
    "walk_bump_off": "flat ground, 1 km/h, bump layer disabled",
    "walk_bump_on": "flat ground, 1 km/h, all layers on",
    "wedges_ankle_on": "two wedges (rolled, pitched), all layers on",
    "wedges_ankle_off": "two wedges (rolled, pitched), ankle orientation layer disabled",
}


load = walk_metrics.rows  # one reader of the CSV exports


def column(rows, name):
    return [float(r[name]) for r in rows if r.get(name, "") not in ("", None)]


def quat_pitch_roll(w, x, y, z):
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    return pitch, roll


class Run:
    def __init__(self, run_dir, name):
        d = os.path.join(run_dir, name)
        self.name = name
        self.sensor = load(d, "walk/sensor/state")
        self.truth = load(d, "walk/sim/ground_truth")
        self.corrections = load(d, "walk/control/correction")
        self.t = column(self.sensor, "stamp.time_s")

    def ok(self):
        return len(self.t) > 10

    def fz(self, foot):
        return column(self.sensor, "feet[%d].ankle_wrench.force.z" % foot)

    def bump_distance(self, foot):
        """Mean corner distance to the ground from the bump compressions (eq. 4), metres."""
        out = []
        for r in self.sensor:
            d = [float(r["feet[%d].bump_compression_m[%d]" % (foot, c)]) for c in range(4)
                 if r["feet[%d].bump_valid[%d]" % (foot, c)] in ("1", "true")]
            out.append(TRAVEL_M - sum(d) / len(d) if d else float("nan"))
        return out

    def touchdowns(self, foot, window_s=0.15):
        """(time, peak Fz, impulse above the weight over window_s) for each touchdown of a foot."""
        fz, t = self.fz(foot), self.t
        events, airborne_since = [], None
        for i in range(1, len(fz)):
            if fz[i] < 10.0:
                airborne_since = airborne_since if airborne_since is not None else t[i]
            elif fz[i] > 30.0 and airborne_since is not None:
                if t[i] - airborne_since > 0.2:
                    j = i
                    peak, impulse = 0.0, 0.0
                    while j < len(fz) and t[j] - t[i] < window_s:
                        peak = max(peak, fz[j])
                        impulse += max(0.0, fz[j] - WEIGHT_N) * (t[j] - t[j - 1])
                        j += 1
                    events.append((t[i], peak, impulse))
                airborne_since = None
        return events

    def min_pelvis_height(self):
        z = column(self.truth, "base_pose.position.z")
        return min(z) if z else float("nan")

    def foot_angles(self, foot):
        t = column(self.truth, "stamp.time_s")
        pr = [quat_pitch_roll(*(float(r["foot_pose[%d].orientation.%s" % (foot, k)]) for k in "wxyz"))
              for r in self.truth]
        return t, [p for p, _ in pr], [r for _, r in pr]

    def layer_output(self, source, field):
        rows = [r for r in self.corrections if r.get("source") == source]
        return column(rows, "stamp.time_s"), {f: column(rows, "feet[%d].%s" % (f, field)) for f in (0, 1)}


def fig_bump_pair(off, on, path, series, ylabel, title, level=None):
    """One panel per foot: series(run, foot) with the bump layer off and on (level: a grey line)."""
    fig, axes = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    for foot, ax in enumerate(axes):
        ax.plot(off.t, series(off, foot), label="bump layer off", lw=0.8)
        ax.plot(on.t, series(on, foot), label="bump layer on", lw=0.8)
        ax.set_ylabel(ylabel % FEET[foot])
        if level is not None:
            ax.axhline(level, color="grey", lw=0.5, ls="--")
        ax.legend(loc="upper right")
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(title)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def fig_forces(off, on, path):
    fig_bump_pair(off, on, path, lambda run, foot: run.fz(foot), "%s sole Fz [N]",
                  "Vertical sole forces (ankle F/T), 1 km/h (cf. paper Fig. 7)", level=WEIGHT_N)


def fig_distance(off, on, path):
    fig_bump_pair(off, on, path, lambda run, foot: run.bump_distance(foot), "%s foot to ground [m]",
                  "Foot distance from the ground, bump sensors (cf. paper Fig. 8)")


def fig_ankle(run, path):
    fig, axes = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    t_c, dpitch = run.layer_output("ankle_orientation", "ankle_dpitch")
    _, droll = run.layer_output("ankle_orientation", "ankle_droll")
    for foot, ax in enumerate(axes):
        t_g, pitch, roll = run.foot_angles(foot)
        ax.plot(t_c, [math.degrees(v) for v in dpitch[foot]], label="controller d_pitch", lw=0.8)
        ax.plot(t_c, [math.degrees(v) for v in droll[foot]], label="controller d_roll", lw=0.8)
        ax.plot(t_g, [math.degrees(v) for v in pitch], label="foot pitch (truth)", lw=0.8, ls="--")
        ax.plot(t_g, [math.degrees(v) for v in roll], label="foot roll (truth)", lw=0.8, ls="--")
        ax.set_ylabel("%s foot [deg]" % FEET[foot])
        ax.legend(loc="upper right", fontsize=7)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle("Ankle orientation controller output and foot angle on two wedges (cf. Figs. 9-10)")
    fig.savefig(path, dpi=110)
    plt.close(fig)


def touchdown_stats(run):
    events = run.touchdowns(0) + run.touchdowns(1)
    if not events:
        return "no touchdowns found", float("nan"), float("nan"), float("nan")
    peaks = [p for _, p, _ in events]
    impulses = [i for _, _, i in events]
    return "%d touchdowns" % len(events), sum(peaks) / len(peaks), sum(impulses) / len(impulses), max(peaks)


def write_metrics(run_dir, name):
    """<run_dir>/<run>/metrics.json (results/<run>/ from scripts/demo): the issue's fields, from walk_metrics."""
    m = walk_metrics.evaluate(os.path.join(run_dir, name), URDF)
    out = {
        "condition": CONDITIONS.get(name, name),
        "fell": m["fell"], "fell_at_s": m["fell_at_s"],
        "distance_walked_m": m["distance_walked_m"], "steps_completed": m["steps_completed"],
        "peak_touchdown_force_over_weight": m["peak_touchdown_force_over_weight_mean"],
        "peak_touchdown_force_over_weight_max": m["peak_touchdown_force_over_weight_max"],
        "impulse_50ms_Ns": m["impulse_50ms_Ns_mean"],
        "touchdown_timing_error_s": m["touchdown_timing_error_s_mean"],
        "zmp_rms_m": m.get("zmp_rms_m"), "com_rms_m": m.get("com_rms_m"),
        "torso_pitch_rms_rad": m["torso_pitch_rms_rad"], "torso_roll_rms_rad": m["torso_roll_rms_rad"],
        "final_feet_error_m": m["final_feet_error_m"],
    }
    os.makedirs(os.path.join(run_dir, name), exist_ok=True)
    with open(os.path.join(run_dir, name, "metrics.json"), "w") as f:
        json.dump(out, f, indent=1)
    return out


def snapshot_lines(run_dir, runs):
    """The simulator's PNG snapshots (results/<run>/snapshot_N.png, one per wedge at mid-stance of the
    step planned onto it; scripts/snapshot_times.py), side by side per run."""
    lines = []
    for run in runs:
        folder = os.path.join(run_dir, run.name)
        shots = sorted(f for f in os.listdir(folder) if f.startswith("snapshot_")) if os.path.isdir(folder) else []
        if shots:
            lines += ["%s, at mid-stance of the step planned onto each wedge (MuJoCo render):" % run.name, "",
                      " ".join("![%s %s](%s/%s)" % (run.name, f, run.name, f) for f in shots), ""]
    return lines


def run_summary(m):
    """What happened, in words, then the numbers."""
    if m["fell"]:
        what = "fell at %.1f s after %.2f m" % (m["fell_at_s"], m["distance_walked_m"])
    else:
        errs = m["final_feet_error_m"]
        kept = errs and max(errs) <= 0.10
        what = "walked to the end (%.2f m)%s" % (m["distance_walked_m"], "" if kept else ", but lost pace")
    errs = ", ".join("%.3f" % e for e in m["final_feet_error_m"]) or "n/a"
    return "%s; touchdown peak %.2f x weight (max %.2f); torso pitch/roll RMS %.1f/%.1f deg; final feet vs plan %s m" % (
        what, m["peak_touchdown_force_over_weight"], m["peak_touchdown_force_over_weight_max"],
        math.degrees(m["torso_pitch_rms_rad"]), math.degrees(m["torso_roll_rms_rad"]), errs)


def bump_verdict(m_off, m_on):
    """The paper's first claim against the bounds of issue 10, item 1, in words."""
    if m_off["fell"] or m_on["fell"] or not m_on["final_feet_error_m"]:
        return "the comparison does not hold: a walk fell or did not finish"
    ratio = m_on["peak_touchdown_force_over_weight"] / m_off["peak_touchdown_force_over_weight"]
    harder = m_on["peak_touchdown_force_over_weight_max"] > m_off["peak_touchdown_force_over_weight_max"]
    feet = max(m_on["final_feet_error_m"])
    holds = ratio <= 0.6 and not harder and feet <= 0.02
    return ("the bump layer %s: mean touchdown peak %.2f of its value with the layer off (bound 0.6), "
            "hardest touchdown %s the worst with it off, ankles %.1f mm from the plan at the end (bound 20 mm)"
            % ("softens the touchdowns as the paper says" if holds else "misses a bound", ratio,
               "above" if harder else "below", feet * 1e3))


def main(run_dir):
    lines = ["# Experiments in simulation", "",
             "Paper: Abdolahnezhad et al., Surena V. Every run: the whole process architecture in lockstep",
             "(sim, planner, four feedback layers, commander) at 200 Hz, recorded to MCAP in this folder.", ""]
    off, on = Run(run_dir, "walk_bump_off"), Run(run_dir, "walk_bump_on")
    if off.ok() and on.ok():
        fig_forces(off, on, os.path.join(run_dir, "fig7_sole_forces.png"))
        fig_distance(off, on, os.path.join(run_dir, "fig8_foot_distance.png"))
        lines += ["## 1. Walking at 1 km/h, bump layer off vs on", "",
                  "| run | touchdowns | mean peak Fz [N] | max peak Fz [N] | mean impulse above weight, 150 ms [N s] |",
                  "|---|---|---|---|---|"]
        for run in (off, on):
            n, mean_peak, mean_imp, max_peak = touchdown_stats(run)
            lines.append("| %s | %s | %.0f | %.0f | %.2f |" % (run.name, n, mean_peak, max_peak, mean_imp))
        m_off, m_on = write_metrics(run_dir, off.name), write_metrics(run_dir, on.name)
        lines += ["", ("Ground truth (largest contact force in the 50 ms after first contact, at the 1 kHz physics rate, "
                         "over the weight %.0f N):" % WEIGHT_N),
                  "- bump off: " + run_summary(m_off), "- bump on: " + run_summary(m_on),
                  "- " + bump_verdict(m_off, m_on),
                  "", "![sole forces](fig7_sole_forces.png)", "", "![foot distance](fig8_foot_distance.png)", ""]
    else:
        lines += ["## 1. Walking at 1 km/h: runs missing or empty (see the .log files)", ""]
    w_on, w_off = Run(run_dir, "wedges_ankle_on"), Run(run_dir, "wedges_ankle_off")
    if w_on.ok():
        fig_ankle(w_on, os.path.join(run_dir, "fig9_10_ankle_on_wedges.png"))
        lines += ["## 2. Two unseen inclined obstacles (one rolled, one pitched)", ""]
        for run in (w_on, w_off):
            if not run.ok():
                continue
            t_c, dpitch = run.layer_output("ankle_orientation", "ankle_dpitch")
            _, droll = run.layer_output("ankle_orientation", "ankle_droll")
            peak_p = max((abs(v) for f in (0, 1) for v in dpitch[f]), default=0.0)
            peak_r = max((abs(v) for f in (0, 1) for v in droll[f]), default=0.0)
            n, mean_peak, _, max_peak = touchdown_stats(run)
            lines.append("- %s: %s. Peak controller |d_pitch| %.1f deg, |d_roll| %.1f deg; %s, max peak Fz %.0f N"
                         % (run.name, run_summary(write_metrics(run_dir, run.name)), math.degrees(peak_p),
                            math.degrees(peak_r), n, max_peak))
        lines += ["", "![ankle controller on wedges](fig9_10_ankle_on_wedges.png)", ""]
        lines += snapshot_lines(run_dir, (w_on, w_off))
    campaign = os.path.join(run_dir, CAMPAIGN, "summary.md")
    if os.path.exists(campaign):
        with open(os.path.join(run_dir, CAMPAIGN, "summary.csv")) as f:
            courses = len({row["course"] for row in csv.DictReader(f)})
        with open(campaign) as f:
            lines += ["## 3. Random courses (scripts/courses.py: %d seeded courses, per configuration)" % courses, "",
                      "Crossed: no fall, the whole plan walked, final feet within 10 cm of the plan. Torso RMS: "
                      "until the fall, if any. Per course and run: "
                      "%s/summary.csv." % CAMPAIGN, "", f.read()]
    with open(os.path.join(run_dir, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results")
