#!/usr/bin/env python3
"""Issue 10, item 1 (the paper's Figs. 7-8) on two recorded lockstep walks (walk_export CSV folders) of the
default stack on flat ground at 1 km/h: OFF with the bump layer disabled, ON with every layer. From ground
truth (scripts/walk_metrics.py): neither fell; with the layer on the mean touchdown peak (50 ms after first
contact, over body weight) is at most 0.6 of its value with it off, no touchdown is harder than the worst
with it off, and both ankles end within 2 cm of the plan. Prints every number; exits 1 naming what failed.
Usage: check_bump_experiment.py OFF_DIR ON_DIR URDF"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import walk_metrics  # noqa: E402


def main(off_dir, on_dir, urdf):
    off, on = walk_metrics.evaluate(off_dir, urdf), walk_metrics.evaluate(on_dir, urdf)
    mean_off, mean_on = off["peak_touchdown_force_over_weight_mean"], on["peak_touchdown_force_over_weight_mean"]
    max_off, max_on = off["peak_touchdown_force_over_weight_max"], on["peak_touchdown_force_over_weight_max"]
    feet = on["final_feet_error_m"]
    print("touchdowns off / on: %d / %d" % (off["touchdowns"], on["touchdowns"]))
    print("mean peak x weight off / on: %.3f / %.3f (ratio %.3f)" % (mean_off, mean_on, mean_on / mean_off))
    print("max peak x weight off / on: %.3f / %.3f" % (max_off, max_on))
    print("final feet from the plan, layer on: %.1f / %.1f mm (off: %s mm)"
          % (feet[0] * 1e3, feet[1] * 1e3, " / ".join("%.1f" % (e * 1e3) for e in off["final_feet_error_m"])))
    failures = []
    if off["fell"] or on["fell"]:
        failures.append("a walk fell (off %s, on %s)" % (off["fell_at_s"], on["fell_at_s"]))
    if off["touchdowns"] < 8 or on["touchdowns"] < 8:
        failures.append("too few touchdowns to judge")
    if not mean_on <= 0.6 * mean_off:
        failures.append("the layer does not soften the touchdowns to 0.6 of off")
    if not max_on <= max_off:
        failures.append("a touchdown with the layer on is harder than the worst with it off")
    if not max(feet) <= 0.02:
        failures.append("an ankle ends more than 2 cm from the plan with the layer on")
    for failure in failures:
        print("FAIL: " + failure)
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    sys.exit(main(*sys.argv[1:]))
