"""Checks that a recorded walk ended held in double support: not fallen, both feet on the ground and
loaded (at least 20 % of the weight each), both ankles within 5 mm of
standing height (0.055 m). Ground truth from the
simulator. Usage: check_double_support.py CSV_DIR [--no-fall-only] (walk_export's output); with
--no-fall-only the end state is printed and only a fall fails."""
import csv
import os
import sys

sys.path.insert(0, "scripts")
import walk_metrics  # noqa: E402

csv_dir = sys.argv[1]
m = walk_metrics.evaluate(csv_dir, "config/robot/surena_v.urdf")
last = list(csv.DictReader(open(os.path.join(csv_dir, "walk.sim.ground_truth.csv"))))[-1]
forces = [float(last["contact_wrench[%d].force.z" % f]) for f in (0, 1)]
heights = [float(last["foot_pose[%d].position.z" % f]) for f in (0, 1)]
print("fell: %s; at the end: contact force %.0f / %.0f N (weight %.0f N), ankles %.4f / %.4f m up"
      % (m["fell"], forces[0], forces[1], m["weight_n"], heights[0], heights[1]))
problems = []
if m["fell"]:
    problems.append("the robot fell at %.2f s" % m["fell_at_s"])
if "--no-fall-only" not in sys.argv[2:]:
    if min(forces) < 0.2 * m["weight_n"]:
        problems.append("a foot carries less than 20 % of the weight")
    if max(abs(h - 0.055) for h in heights) > 0.005:
        problems.append("an ankle is not at standing height (0.055 m)")
print("\n".join("FAIL: " + p for p in problems) or
      ("did not fall" if "--no-fall-only" in sys.argv[2:] else "held in double support"))
sys.exit(1 if problems else 0)
