#!/usr/bin/env python3
"""The course campaign: N seeded random courses (scripts/course_gen.py), each walked in lockstep by the
whole process architecture with every layer on, then with each layer disabled in turn, then with all
four off; judged from the simulator's ground truth (scripts/walk_metrics.py).

Writes OUT/summary.csv (one row per course and configuration) and OUT/summary.md (success rate per
configuration and per obstacle kind); recordings are deleted after evaluation unless --keep.
A progress line per run: "course 12/50 (rolled+board), bump_layer off: crossed".

usage: courses.py [--courses 50] [--first-seed 1] [--configs all_on,...] [--out results/courses]
                  [--max-slope-deg 12] [--max-height-m 0.025] [--sim-time-s 16] [--jobs 2] [--set KEY=VALUE]... [--keep]"""
import argparse
import concurrent.futures
import csv
import math
import os
import queue
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import course_gen  # noqa: E402
import walk_metrics  # noqa: E402

LAYERS = ("force_layer", "bump_layer", "ankle_orientation", "zmp_admittance")
CONFIGS = {"all_on": ()} | {name + "_off": (name,) for name in LAYERS} | {"all_off": LAYERS}
URDF = "config/robot/surena_v.urdf"
FIELDS = ("course", "obstacle_kinds", "configuration", "fell", "fell_at_s", "crossed", "plan_finished",
          "distance_walked_m", "steps_completed", "final_feet_error_m", "peak_over_weight_mean",
          "peak_over_weight_max", "torso_pitch_rms_deg", "torso_roll_rms_deg")


def walk(scenario, inactive, run_dir, sim_time_s, domain, overrides=()):
    """One lockstep run of config/launch/walk_full.yaml on `scenario` in DDS domain `domain`; returns the
    CSV folder. Lockstep: the result does not depend on how many runs share the machine."""
    mcap = os.path.join(run_dir, "run.mcap")
    cmd = ["walk_launch", "config/launch/walk_full.yaml", "--duration", "600",
           "--set", "sim.scenario=" + scenario, "--set", "sim.max_sim_time_s=%g" % sim_time_s,
           "--set", "recorder.output=" + mcap, "--set", "recorder.overwrite=true"]
    for name in inactive:
        cmd += ["--inactive", name]
    # The frame trees are for looking at a run in Foxglove; a campaign only judges, so their publisher is not
    # started (an inactive one would still take every tick: docs/timing.md).
    cmd += ["--skip", "state_publisher"]
    for override in overrides:
        cmd += ["--set", override]
    env = dict(os.environ, WALK_DOMAIN_ID=str(domain))
    log_path = os.path.join(run_dir, "launch.log")
    with open(log_path, "w") as log:
        code = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, env=env).returncode
    if code != 0:  # the rows so far are in summary.csv already; this run's folder stays for a look
        raise SystemExit("courses.py: walk_launch exited with %d for %s; its log: %s" % (code, run_dir, log_path))
    csv_dir = os.path.join(run_dir, "csv")
    subprocess.run(["walk_export", mcap, csv_dir], stdout=subprocess.DEVNULL, check=True)
    return csv_dir


def judge(csv_dir, seed, kinds, config):
    m = walk_metrics.evaluate(csv_dir, URDF)
    final = max(m["final_feet_error_m"], default=float("nan"))
    # No fall, the whole plan walked, and the pace kept (final feet within 10 cm of the plan).
    crossed = (not m["fell"]) and m["plan_finished"] and final <= 0.10
    return {"course": seed, "obstacle_kinds": kinds,
            "configuration": config, "fell": m["fell"], "fell_at_s": m["fell_at_s"], "crossed": crossed,
            "plan_finished": m["plan_finished"],
            "distance_walked_m": m["distance_walked_m"], "steps_completed": m["steps_completed"],
            "final_feet_error_m": final, "peak_over_weight_mean": m["peak_touchdown_force_over_weight_mean"],
            "peak_over_weight_max": m["peak_touchdown_force_over_weight_max"],
            "torso_pitch_rms_deg": math.degrees(m["torso_pitch_rms_rad"]),
            "torso_roll_rms_deg": math.degrees(m["torso_roll_rms_rad"])}


def outcome(row):
    if row["crossed"]:
        return "crossed"
    if row["fell"]:
        return "fell at %.1f s" % row["fell_at_s"]
    if not row["plan_finished"]:
        return "still walking when the run ended (%.1f m)" % row["distance_walked_m"]
    return "lost pace (feet %.2f m from the plan)" % row["final_feet_error_m"]


def summary_table(rows, configs):
    """Markdown: success rate per configuration, and per obstacle kind for each configuration."""
    kinds = sorted({k for r in rows for k in r["obstacle_kinds"].split("+")})
    head = "| configuration | crossed | fell | " + " | ".join(kinds) + " | torso pitch/roll RMS [deg] |"
    lines = [head, "|" + "---|" * (4 + len(kinds))]
    for config in configs:
        mine = [r for r in rows if r["configuration"] == config]
        if not mine:
            continue
        per_kind = []
        for kind in kinds:
            having = [r for r in mine if kind in r["obstacle_kinds"].split("+")]
            per_kind.append("%d/%d" % (sum(r["crossed"] for r in having), len(having)) if having else "-")
        mean = lambda key: sum(r[key] for r in mine) / len(mine)
        lines.append("| %s | %d/%d (%.0f %%) | %d | %s | %.1f / %.1f |" % (
            config, sum(r["crossed"] for r in mine), len(mine), 100.0 * sum(r["crossed"] for r in mine) / len(mine),
            sum(r["fell"] for r in mine), " | ".join(per_kind), mean("torso_pitch_rms_deg"), mean("torso_roll_rms_deg")))
    return "\n".join(lines) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--courses", type=int, default=50)
    p.add_argument("--first-seed", type=int, default=1)
    p.add_argument("--configs", default=",".join(CONFIGS), help="comma-separated, of: " + ", ".join(CONFIGS))
    p.add_argument("--out", default="results/courses")
    p.add_argument("--max-slope-deg", type=float, default=12.0)
    p.add_argument("--max-height-m", type=float, default=0.025)
    p.add_argument("--sim-time-s", type=float, default=16.0)
    p.add_argument("--keep", action="store_true", help="keep every recording")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="passed to walk_launch for every run (e.g. ankle_orientation.kr=3)")
    p.add_argument("--jobs", type=int, default=2, help="runs at once, each in its own DDS domain from WALK_DOMAIN_ID")
    a = p.parse_args()
    if a.courses < 1 or a.jobs < 1:
        p.error("--courses and --jobs must be at least 1")
    configs = a.configs.split(",")
    unknown = [c for c in configs if c not in CONFIGS]
    if unknown:
        p.error("unknown configuration(s) %s; known: %s" % (", ".join(unknown), ", ".join(CONFIGS)))
    os.makedirs(a.out, exist_ok=True)
    runs = []
    for i in range(a.courses):
        seed = a.first_seed + i
        scenario = os.path.join(a.out, "course_%03d.yaml" % seed)
        course = course_gen.generate(seed, a.max_slope_deg, a.max_height_m)
        with open(scenario, "w") as s:
            s.write(course_gen.to_yaml(course))
        runs += [(i, seed, course_gen.kinds(course), scenario, config) for config in configs]
    domains = queue.Queue()
    for slot in range(a.jobs):
        domains.put(int(os.environ.get("WALK_DOMAIN_ID", "51")) + slot)

    def one(run):
        i, seed, kinds, scenario, config = run
        run_dir = os.path.join(a.out, "course_%03d" % seed, config)
        os.makedirs(run_dir, exist_ok=True)
        domain = domains.get()
        try:
            row = judge(walk(scenario, CONFIGS[config], run_dir, a.sim_time_s, domain, a.set), seed, kinds, config)
        finally:
            domains.put(domain)
        if not a.keep:
            shutil.rmtree(run_dir)
        return i, row

    rows = []
    with open(os.path.join(a.out, "summary.csv"), "w", newline="") as f, \
            concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        out = csv.DictWriter(f, FIELDS)
        out.writeheader()
        for i, row in pool.map(one, runs):
            rows.append(row)
            out.writerow(row)
            f.flush()
            print("course %d/%d (%s), %s: %s" % (i + 1, a.courses, row["obstacle_kinds"],
                  row["configuration"].replace("_off", " off").replace("all_on", "all layers on"), outcome(row)),
                  flush=True)
    with open(os.path.join(a.out, "summary.md"), "w") as f:
        f.write(summary_table(rows, configs))
    print(summary_table(rows, configs))


if __name__ == "__main__":
    main()
