#!/usr/bin/env python3
"""After a layer process was stopped mid-walk: find the tick it stopped delivering, the size of its
last correction, and the largest per-tick change of the commander's applied (summed) correction
around that tick. Usage: check_layer_drop.py CSV_DIR LAYER --min-last M --max-step M"""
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
p.add_argument("--min-last", type=float, required=True)
p.add_argument("--max-step", type=float, required=True)
a = p.parse_args()

mine = [r for r in rows(a.dir, "walk/control/correction") if r["source"] == a.layer]
ticks = [int(r["stamp.tick"]) for r in mine]
# A gap of more than 10 ticks (0.05 s) is the stop; single missing ticks at start-up are discovery.
gaps = [(t0, t1) for t0, t1 in zip(ticks, ticks[1:]) if t1 - t0 > 10]
if not gaps:
    sys.exit("FAIL: %s never stopped delivering (ticks %d..%d)" % (a.layer, ticks[0], ticks[-1]))
drop_tick, back_tick = gaps[0]
last = next(r for r in mine if int(r["stamp.tick"]) == drop_tick)
last_dz = max(abs(float(last["feet[%d].ankle_dz" % f])) for f in (0, 1))
print("%s stopped after tick %d, back at tick %d; its last |ankle_dz| %.4f m" % (a.layer, drop_tick, back_tick, last_dz))

applied = {int(r["stamp.tick"]): r for r in rows(a.dir, "walk/commander/applied_correction")}
worst, at = 0.0, None
for t in range(drop_tick - 20, back_tick + 200):
    if t in applied and t - 1 in applied:
        for f in (0, 1):
            key = "feet[%d].ankle_dz" % f
            step = abs(float(applied[t][key]) - float(applied[t - 1][key]))
            if step > worst:
                worst, at = step, t
print("largest per-tick change of the applied ankle_dz from the drop to 1 s after the rejoin: %.5f m at tick %s"
      % (worst, at))
failed = []
if last_dz < a.min_last:
    failed.append("the layer's last correction %.4f m is below %.4f m: a step could not show" % (last_dz, a.min_last))
if worst > a.max_step:
    failed.append("applied correction stepped %.5f m > %.5f m" % (worst, a.max_step))
for f in failed:
    print("FAIL: " + f)
sys.exit(1 if failed else 0)
