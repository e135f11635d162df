#!/usr/bin/env python3
"""After a layer process was stopped mid-walk: find the tick it stopped delivering, the size of its
last correction, and the largest per-tick change of the commander's applied (summed) correction
around that tick, over the given correction fields.
Usage: check_layer_drop.py CSV_DIR LAYER --fields com_offset.x com_offset.y --min-last M --max-step M"""
import argparse
import csv
import os
import sys


def rows(d, topic):
    with open(os.path.join(d, topic.replace("/", ".") + ".csv")) as f:
        return list(csv.DictReader(f))


p = argparse.ArgumentParser()
p.add_argument("dir")
p.add_argument("layer")
p.add_argument("--fields", nargs="+", default=["feet[0].ankle_dz", "feet[1].ankle_dz"])
p.add_argument("--min-last", type=float, required=True)
p.add_argument("--max-step", type=float, required=True)
a = p.parse_args()

mine = [r for r in rows(a.dir, "walk/control/correction") if r["source"] == a.layer]
ticks = [int(r["stamp.tick"]) for r in mine]
# A gap of more than 10 ticks (0.05 s) is the stop; single missing ticks at start-up are discovery.
gaps = [(t0, t1) for t0, t1 in zip(ticks, ticks[1:]) if t1 - t0 > 10]
if not gaps:
    sys.exit("FAIL: %s never stopped delivering (ticks %d..%d)" % (a.layer, ticks[0], ticks[-1]))
# Every gap of more than 0.05 s is a stop and restart (the test may stop the layer more than once, so that
# at least one stop lands while its correction is large: in real time the stop's timing is not ours).
applied = {int(r["stamp.tick"]): r for r in rows(a.dir, "walk/commander/applied_correction")}
failed = []
largest_last = 0.0
for drop_tick, back_tick in gaps:
    last = next(r for r in mine if int(r["stamp.tick"]) == drop_tick)
    last_value = max(abs(float(last[k])) for k in a.fields)
    largest_last = max(largest_last, last_value)
    worst, at = 0.0, None
    for t in range(drop_tick - 20, back_tick + 200):
        if t in applied and t - 1 in applied:
            for key in a.fields:
                step = abs(float(applied[t][key]) - float(applied[t - 1][key]))
                if step > worst:
                    worst, at = step, t
    print("%s stopped after tick %d, back at tick %d; last correction (largest of %s) %.4f; largest per-tick "
          "change of the applied correction from the drop to 1 s after the rejoin %.5f at tick %s"
          % (a.layer, drop_tick, back_tick, " ".join(a.fields), last_value, worst, at))
    if worst > a.max_step:
        failed.append("applied correction stepped %.5f > %.5f in one tick (stop after tick %d)"
                      % (worst, a.max_step, drop_tick))
if largest_last < a.min_last:
    failed.append("no stop landed with the layer's correction above %.4f (largest %.4f): a step could not show"
                  % (a.min_last, largest_last))
for f in failed:
    print("FAIL: " + f)
sys.exit(1 if failed else 0)
