#!/usr/bin/env python3
"""The chaos campaign: real-time walks of the full stack (config/launch/walk_full.yaml) during which
random non-required processes are killed (SIGKILL), hung (SIGSTOP for 0.2-3 s, then SIGCONT) or
disabled and enabled again through walkctl, at random times; seeded, so a campaign can be repeated.

Per fault: the walk, its kind, target and time, and how long the target's corrections were missing from
walk/control/correction (a layer) or its frames from walk/tf/* (the state publisher). Per walk: fell or
not (simulator truth, scripts/walk_metrics.py), the largest per-tick joint-target step against the
limiter's cut (URDF velocity limit x tick), recorder drops and samples lost upstream, and the Fast DDS
shared-memory files left in /dev/shm that no process uses. Writes OUT/faults.csv, OUT/walks.csv and
OUT/summary.md. Real time on purpose: faults must land mid-step, as on a robot.

usage: chaos.py [--walks 10] [--faults-per-walk 5] [--seed 1] [--sim-time-s 20] [--courses]
                [--out results/chaos] [--keep]"""
import argparse
import csv
import os
import random
import re
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import course_gen  # noqa: E402
import walk_metrics  # noqa: E402

URDF = "config/robot/surena_v.urdf"
LAYERS = ("force_layer", "bump_layer", "ankle_orientation", "zmp_admittance")
# Processes a fault may hit: every one the launch file restarts (restart: on_failure). Not the simulator
# (it is the robot), the planner and commander (their loss is a safe stop or a hold, docs/decisions.md)
# or the recorder (its file is how the walk is judged).
TARGETS = LAYERS + ("state_publisher",)
KINDS = ("kill", "hang", "toggle")
TICK_S = 0.005
LIMITER_CUT_RAD = 6.0 * TICK_S  # URDF velocity limit 6 rad/s on every joint, one 200 Hz tick
UP_TIMEOUT_S = 60.0


def walkctl(*args, timeout=15.0):
    done = subprocess.run(["walkctl", *args], capture_output=True, text=True, timeout=timeout)
    return done.returncode, done.stdout


def pids():
    """Process name -> pid of the running processes, from walkctl list's launcher table."""
    _, out = walkctl("list")
    table = out.split("PROCESS", 1)[-1].splitlines()[1:]
    return {f[0]: int(f[2]) for f in (line.split() for line in table) if len(f) >= 3 and f[1] == "running"}


def all_up(names):
    deadline = time.monotonic() + UP_TIMEOUT_S
    while time.monotonic() < deadline:
        _, out = walkctl("list")
        running = {line.split()[0] for line in out.splitlines() if " active " in line}
        if set(names) <= running:
            return True
        time.sleep(0.5)
    return False


def live_pid(target, known_pids):
    """The target's pid, asking walkctl again while the known one is gone (a restart in progress: the
    launcher's table can lag the restart by its 0.2 s status period)."""
    for _ in range(5):
        pid = known_pids.get(target)
        if pid is not None and os.path.exists("/proc/%d" % pid):
            return pid
        time.sleep(0.3)
        known_pids.update(pids())
    return None


def inject(fault, rng, known_pids):
    """Applies one fault now; returns (what was done, seconds the target was hung or disabled).
    known_pids: name -> pid, asked of walkctl only when a name is missing (walkctl list takes a second)."""
    kind, target = fault["kind"], fault["target"]
    if kind == "toggle":
        walkctl("disable", target)
        started = time.monotonic()
        time.sleep(rng.uniform(0.2, 2.0))
        walkctl("enable", target)
        return "done", time.monotonic() - started
    pid = live_pid(target, known_pids)
    if pid is None:
        return "not running", 0.0
    try:
        if kind == "kill":
            os.kill(pid, signal.SIGKILL)  # the launcher restarts it (restart: on_failure) under a new pid
            del known_pids[target]
            return "done", 0.0
        os.kill(pid, signal.SIGSTOP)
        started = time.monotonic()
        time.sleep(rng.uniform(0.2, 3.0))
        os.kill(pid, signal.SIGCONT)
        return "done", time.monotonic() - started
    except ProcessLookupError:  # it ended between the look-up and the signal
        known_pids.pop(target, None)
        return "not running", 0.0


rows = walk_metrics.rows  # a topic's CSV rows from walk_export's folder, [] when it has none


def largest_gap_s(times, t0, t1):
    """The longest stretch without a message between t0 and t1 + 3 s (log times in s)."""
    inside = [t for t in times if t0 - 0.5 <= t <= t1 + 3.0]
    edges = [t0] + inside + [t1 + 3.0]
    return max(b - a for a, b in zip(edges, edges[1:]))


def judge_faults(csv_dir, faults):
    corrections = rows(csv_dir, "walk/control/correction")
    frames = [int(r["log_time_ns"]) * 1e-9 for r in rows(csv_dir, "walk/tf/estimated")]
    for fault in faults:
        if fault["target"] == "state_publisher":
            times = frames
        else:
            times = [int(r["log_time_ns"]) * 1e-9 for r in corrections if r["source"] == fault["target"]]
        fault["missing_s"] = largest_gap_s(times, fault["wall_s"], fault["wall_s"] + fault["lasted_s"])


def largest_joint_step_rad(csv_dir):
    commands = rows(csv_dir, "walk/commander/joint_command")
    steps = [max(abs(float(b["position[%d]" % j]) - float(a["position[%d]" % j])) for j in range(12))
             for a, b in zip(commands, commands[1:]) if int(b["stamp.tick"]) == int(a["stamp.tick"]) + 1]
    return max(steps, default=float("nan"))


def recorder_counts(log_text):
    dropped = lost = 0
    for m in re.finditer(r"walk_record: \S+ +\d+ recorded +(\d+) dropped +(\d+) lost", log_text):
        dropped += int(m.group(1))
        lost += int(m.group(2))
    return dropped, lost


def stale_shm():
    """Fast DDS files in /dev/shm that no process maps or holds open (tests/system/lib.sh, unused_shm)."""
    names = [n for n in os.listdir("/dev/shm") if re.match(r"^(fastrtps_|fast_datasharing_|sem\.fastrtps_)", n)]
    used = set()
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open("/proc/%s/maps" % pid) as maps:
                used.update(m.group(0) for m in re.finditer(r"/dev/shm/\S+", maps.read()))
            for fd in os.listdir("/proc/%s/fd" % pid):
                target = os.readlink("/proc/%s/fd/%s" % (pid, fd))
                if target.startswith("/dev/shm/"):
                    used.add(target)
        except OSError:
            continue
    return [n for n in names if "/dev/shm/" + n not in used]


def plan_faults(rng, count, sim_time_s):
    # Faults start after the first step (3 s) and leave the last 2 s to show the walk recovered.
    times = sorted(rng.uniform(3.0, sim_time_s - 2.0) for _ in range(count))
    return [{"at_s": t, "kind": rng.choice(KINDS), "target": rng.choice(TARGETS)} for t in times]


def walk(index, a, rng, out_dir):
    run_dir = os.path.join(out_dir, "walk_%03d" % index)
    os.makedirs(run_dir, exist_ok=True)
    scenario = "flat"
    cmd = ["walk_launch", "config/launch/walk_full.yaml", "--duration", "300",
           "--set", "sim.timing=realtime", "--set", "sim.max_sim_time_s=%g" % a.sim_time_s,
           # Real time: the commander drops a late layer within the tick (docs/timing.md), not after 0.5 s.
           "--set", "commander.correction_deadline_s=0.003",
           "--set", "recorder.output=" + os.path.join(run_dir, "walk.mcap"), "--set", "recorder.overwrite=true"]
    if a.courses:
        seed = a.seed * 1000 + index
        scenario = os.path.join(run_dir, "course.yaml")
        with open(scenario, "w") as f:
            f.write(course_gen.to_yaml(course_gen.generate(seed, 12.0, 0.025)))
        cmd += ["--set", "sim.scenario=" + scenario]
    faults = plan_faults(rng, a.faults_per_walk, a.sim_time_s)
    log_path = os.path.join(run_dir, "launch.log")
    shm_before = set(os.listdir("/dev/shm"))  # only what this walk leaves behind counts
    with open(log_path, "w") as log:
        launcher = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
        try:
            if not all_up(("sim", "planner", "commander") + TARGETS):
                raise SystemExit("chaos.py: walk %d: the stack did not come up in %.0f s (%s)"
                                 % (index, UP_TIMEOUT_S, log_path))
            known_pids = pids()
            start = time.monotonic()  # real time: sim time ~ wall time since the stack came up
            for fault in faults:
                time.sleep(max(0.0, fault["at_s"] - (time.monotonic() - start)))
                fault["wall_s"] = time.time()
                fault["result"], fault["lasted_s"] = inject(fault, rng, known_pids)
                fault["sim_s"] = time.monotonic() - start
            code = launcher.wait(timeout=a.sim_time_s + 120)
        finally:
            if launcher.poll() is None:
                launcher.send_signal(signal.SIGINT)
                launcher.wait(timeout=60)
    with open(log_path) as f:
        log_text = f.read()
    csv_dir = os.path.join(run_dir, "csv")
    subprocess.run(["walk_export", os.path.join(run_dir, "walk.mcap"), csv_dir], stdout=subprocess.DEVNULL,
                   check=True)
    m = walk_metrics.evaluate(csv_dir, URDF)
    judge_faults(csv_dir, faults)
    dropped, lost = recorder_counts(log_text)
    result = {"walk": index, "scenario": "flat" if not a.courses else "course %d" % (a.seed * 1000 + index),
              "exit_code": code, "fell": m["fell"], "fell_at_s": m["fell_at_s"],
              "largest_joint_step_rad": largest_joint_step_rad(csv_dir), "limiter_cut_rad": LIMITER_CUT_RAD,
              "recorder_dropped": dropped, "lost_upstream": lost,
              "stale_shm_files": len(set(stale_shm()) - shm_before),
              "faults": len(faults)}
    if not a.keep:
        for name in ("walk.mcap",):
            os.remove(os.path.join(run_dir, name))
    return result, faults


def summary(walks, faults):
    lines = ["# Chaos campaign", "",
             "| faults | kill | hang | toggle | walks | fell | largest joint step [rad] (cut %.3f) | "
             "recorder drops | lost upstream | stale /dev/shm files |" % LIMITER_CUT_RAD,
             "|---|---|---|---|---|---|---|---|---|---|"]
    by_kind = {k: sum(f["kind"] == k for f in faults) for k in KINDS}
    lines.append("| %d | %d | %d | %d | %d | %d | %.4f | %d | %d | %d |" % (
        len(faults), by_kind["kill"], by_kind["hang"], by_kind["toggle"], len(walks),
        sum(w["fell"] for w in walks), max(w["largest_joint_step_rad"] for w in walks),
        sum(w["recorder_dropped"] for w in walks), sum(w["lost_upstream"] for w in walks),
        max(w["stale_shm_files"] for w in walks)))
    lines += ["", "| kind | target | faults | longest outage [s] |", "|---|---|---|---|"]
    for kind in KINDS:
        for target in TARGETS:
            hit = [f for f in faults if f["kind"] == kind and f["target"] == target]
            if hit:
                lines.append("| %s | %s | %d | %.2f |" % (kind, target, len(hit), max(f["missing_s"] for f in hit)))
    return "\n".join(lines) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--walks", type=int, default=10)
    p.add_argument("--faults-per-walk", type=int, default=5)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--sim-time-s", type=float, default=20.0)
    p.add_argument("--courses", action="store_true", help="walk seeded obstacle courses instead of flat ground")
    p.add_argument("--out", default="results/chaos")
    p.add_argument("--keep", action="store_true", help="keep every recording")
    a = p.parse_args()
    if a.walks < 1 or a.faults_per_walk < 0 or a.sim_time_s < 8.0:
        p.error("--walks >= 1, --faults-per-walk >= 0 and --sim-time-s >= 8")
    rng = random.Random(a.seed)
    os.makedirs(a.out, exist_ok=True)
    walks, faults = [], []
    for i in range(a.walks):
        result, hit = walk(i, a, rng, a.out)
        walks.append(result)
        faults += [dict(f, walk=i) for f in hit]
        print("walk %d/%d (%s): %s, %d faults, largest joint step %.4f rad, %d dropped, %d lost" % (
            i + 1, a.walks, result["scenario"], "FELL" if result["fell"] else "walked", len(hit),
            result["largest_joint_step_rad"], result["recorder_dropped"], result["lost_upstream"]), flush=True)
    for name, table in (("walks.csv", walks), ("faults.csv", faults)):
        with open(os.path.join(a.out, name), "w", newline="") as f:
            out = csv.DictWriter(f, list(table[0].keys()) if table else ["walk"])
            out.writeheader()
            out.writerows(table)
    text = summary(walks, faults)
    with open(os.path.join(a.out, "summary.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
