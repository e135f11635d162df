"""The ZMP layer's step adjuster through the processes (walk_export CSV dirs of two lockstep runs of one
course: OFF with step_gain 0, ON with step_gain > 0). Checks that
- ON: the layer's correction carries foothold offsets (feet[f].ankle_dx / ankle_dy), equal to its telemetry;
- ON: the commander applied them (walk/commander/applied_correction, the sum it placed the robot on);
- OFF and ON are bit-identical in ground truth until the first offset leaves zero (lockstep);
- 60 ms after the first offset of at least 1 cm, the moved foot's true position in ON minus OFF points the
  way of the offset (cosine > 0.7) and is at least half of it: the robot's foot went where the layer said."""
import csv
import math
import sys

from check_telemetry import named_values

COLUMNS = ["feet[0].ankle_dx", "feet[0].ankle_dy", "feet[1].ankle_dx", "feet[1].ankle_dy"]
TELEMETRY = ["step_right_dx_m", "step_right_dy_m", "step_left_dx_m", "step_left_dy_m"]


def rows(csv_dir, name):
    return list(csv.DictReader(open("%s/%s.csv" % (csv_dir, name))))


def main(off_dir, on_dir):
    failures = []
    layer = {r["stamp.tick"]: r for r in rows(on_dir, "walk.control.correction") if r["source"] == "zmp_admittance"}
    shown = {r["stamp.tick"]: named_values(r) for r in rows(on_dir, "walk.control.telemetry") if r["source"] == "zmp_admittance"}
    applied = {r["stamp.tick"]: r for r in rows(on_dir, "walk.commander.applied_correction")}
    if len(layer) < 100 or len(applied) < 100 or len(shown) < 100:
        failures.append("too few messages: %d corrections, %d applied, %d telemetry" % (len(layer), len(applied), len(shown)))
    first = None
    for tick in sorted(layer, key=int):
        offsets = [float(layer[tick][c]) for c in COLUMNS]
        if tick in shown and any(abs(shown[tick][n] - v) > 1e-12 for n, v in zip(TELEMETRY, offsets)):
            failures.append("tick %s: correction %s, telemetry %s" % (tick, offsets, [shown[tick][n] for n in TELEMETRY]))
        if tick in applied and any(abs(float(applied[tick][c]) - v) > 1e-9 for c, v in zip(COLUMNS, offsets)):
            failures.append("tick %s: the commander applied %s, the layer sent %s" % (tick, [applied[tick][c] for c in COLUMNS], offsets))
        if first is None and max(abs(v) for v in offsets) >= 0.01:
            first = (int(tick), offsets)
    if first is None:
        print("FAIL: no offset of 1 cm in the run with the step adjuster")
        return 1
    tick, offsets = first
    foot = 0 if math.hypot(offsets[0], offsets[1]) >= math.hypot(offsets[2], offsets[3]) else 1
    offset = offsets[2 * foot:2 * foot + 2]
    print("first offset of 1 cm at tick %d: foot %d by (%.4f, %.4f) m" % (tick, foot, offset[0], offset[1]))
    truth = {name: {int(r["stamp.tick"]): r for r in rows(d, "walk.sim.ground_truth")} for name, d in (("off", off_dir), ("on", on_dir))}
    first_moved = min(int(t) for t in layer if any(abs(float(layer[t][c])) > 0.0 for c in COLUMNS))
    for t in range(first_moved + 1):
        a, b = truth["off"].get(t), truth["on"].get(t)
        if a is None or b is None:
            continue
        if any(a[k] != b[k] for k in ("base_pose.position.x", "base_pose.position.y", "foot_pose[0].position.x")):
            failures.append("the runs differ at tick %d, before any offset (first at tick %d)" % (t, first_moved))
            break
    later = tick + 12  # 60 ms at 200 Hz
    a, b = truth["off"][later], truth["on"][later]
    moved = [float(b["foot_pose[%d].position.%s" % (foot, k)]) - float(a["foot_pose[%d].position.%s" % (foot, k)]) for k in "xy"]
    norm_o, norm_m = math.hypot(*offset), math.hypot(*moved)
    cosine = (moved[0] * offset[0] + moved[1] * offset[1]) / max(norm_o * norm_m, 1e-12)
    print("60 ms later the foot is (%.4f, %.4f) m from where it is without the adjuster: cosine %.2f, %.0f %% of the offset"
          % (moved[0], moved[1], cosine, 100 * norm_m / norm_o))
    if cosine < 0.7 or norm_m < 0.5 * norm_o:
        failures.append("the foot did not go where the offset said")
    print("%d ticks compared; runs identical until tick %d" % (len(layer), first_moved))
    for f in failures[:10]:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
