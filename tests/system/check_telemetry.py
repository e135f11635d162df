"""Layer telemetry in a recording (walk_export CSV dir): every layer of the full stack shows its law each
tick on walk/control/telemetry, and what it shows as its output is what it sent as its correction."""
import csv
import sys

# layer -> (telemetry value, correction column, factor): value x factor == column at every tick; "a+b" is
# the sum of two values (the ZMP layer sends its law's CoM offset plus the foothold keeper's shift)
OUTPUTS = {
    "bump_layer": [("du_right_m", "feet[0].ankle_dz", 1.0), ("du_left_m", "feet[1].ankle_dz", 1.0)],
    "ankle_orientation": [("d_pitch_left_rad", "feet[1].ankle_dpitch", 1.0),
                          ("d_roll_right_rad", "feet[0].ankle_droll", 1.0)],
    "zmp_admittance": [("offset_x_m+keep_com_x_m", "com_offset.x", 1.0), ("offset_y_m+keep_com_y_m", "com_offset.y", 1.0)],
    "force_layer": [("dz_m", "feet[0].ankle_dz", 0.5), ("dz_m", "feet[1].ankle_dz", -0.5)],  # eq. (3)
}


def named_values(row):
    out, i = {}, 0
    while "values[%d].name" % i in row and row["values[%d].name" % i] != "":
        out[row["values[%d].name" % i]] = float(row["values[%d].value" % i])
        i += 1
    return out


def main(csv_dir):
    telemetry = list(csv.DictReader(open(csv_dir + "/walk.control.telemetry.csv")))
    corrections = {(r["source"], r["stamp.tick"]): r for r in csv.DictReader(open(csv_dir + "/walk.control.correction.csv"))}
    failures = []
    for layer, pairs in OUTPUTS.items():
        rows = [r for r in telemetry if r["source"] == layer]
        if len(rows) < 100:
            failures.append("%s: %d telemetry messages" % (layer, len(rows)))
            continue
        compared = 0
        for r in rows:
            values = named_values(r)
            if not values:
                failures.append("%s: tick %s shows nothing" % (layer, r["stamp.tick"]))
                break
            correction = corrections.get((layer, r["stamp.tick"]))
            if correction is None:
                continue
            for name, column, factor in pairs:
                shown = sum(values[part] for part in name.split("+"))
                if abs(factor * shown - float(correction[column])) > 1e-12:
                    failures.append("%s tick %s: %s %g, correction %s %s" % (layer, r["stamp.tick"], name, shown, column, correction[column]))
            compared += 1
        moved = any(abs(named_values(r).get(pairs[0][0].split("+")[0], 0.0)) > 1e-4 for r in rows)
        print("%s: %d telemetry messages, %d compared with its correction, output moved: %s" % (layer, len(rows), compared, moved))
        if not moved:
            failures.append("%s: its output never left zero" % layer)
    for f in failures[:10]:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
