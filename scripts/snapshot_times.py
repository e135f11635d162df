#!/usr/bin/env python3
"""Snapshot list for the simulator (`--set sim.snapshots=...`): one PNG per obstacle of a scenario, taken
at mid-stance of the planned step that lands on it, read from the gait config (step i lands its ankle at
x = step_length * (first_step_fraction + i - 1); the sole centre is 0.035 m ahead of the ankle).

usage: snapshot_times.py SCENARIO.yaml GAIT.yaml OUT_PREFIX   ->   [{time_s: 6.2, file: OUT_PREFIX_1.png}, ...]"""
import sys

import yaml

SOLE_CENTRE_AHEAD_M = 0.035


def mid_stance_s(gait, step):
    """Sim time at mid-stance of the foot that lands at the end of swing `step` (1-based)."""
    g = gait["gait"]
    single_s = g["step_time_s"] - g["double_support_s"]
    touchdown = gait["auto_start_s"] + g["initial_transfer_s"] + (step - 1) * g["step_time_s"] + single_s
    return touchdown + g["double_support_s"] + 0.5 * single_s


def main(scenario_path, gait_path, prefix):
    with open(scenario_path) as f:
        scenario = yaml.safe_load(f)
    with open(gait_path) as f:
        gait = yaml.safe_load(f)
    step_m = gait["gait"]["step_length_m"]
    first = gait["gait"].get("first_step_fraction", 1.0)
    obstacles = (scenario.get("wedges") or []) + (scenario.get("boxes") or [])
    shots = []
    for n, obstacle in enumerate(sorted(obstacles, key=lambda o: o["x_m"]), start=1):
        step = max(1, round((obstacle["x_m"] - SOLE_CENTRE_AHEAD_M) / step_m - first + 1))
        shots.append("{time_s: %.3f, file: %s_%d.png}" % (mid_stance_s(gait, step), prefix, n))
    print("[" + ", ".join(shots) + "]")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
