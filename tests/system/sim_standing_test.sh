#!/usr/bin/env bash
# (a) Standing under position hold, lockstep, 10 s simulated, through the real processes and topics:
# the pelvis stays in its height band (ground truth) and the two measured ankle F/T vertical forces
# sum to the weight within 2 %. Also reports the lockstep real-time factor with the hold commander.
source "$(dirname "$0")/sim_lib.sh"
run_probe standing tests/system/sim_standing.launch.yaml 240

# The probe does not gate the lockstep sim and the control-loop QoS is KEEP_LAST 1: it may miss ticks
# (1-10 % here, under load); the checks below hold on every tick it saw.
check "probe saw at least 75 % of the 2001 ticks" test "$(summary_value "$csv" rows)" -ge 1500
check "... from the first second on" test "$(summary_value "$csv" first_tick)" -le 200
check "last tick is 10 s at 200 Hz" test "$(summary_value "$csv" last_tick)" -eq 2000
check "a re-published tick is the same sample" test "$(summary_value "$csv" duplicate_mismatches)" -eq 0
check "time stamp is tick / 200" csv_awk "$csv" '{ if ($c["time_s"] != $c["tick"] / 200) bad++ } END { exit bad > 0 }'
check "pelvis height stays within 0.7383 +- 0.01 m" \
  csv_awk "$csv" '{ z = $c["base_z"]; if (z < 0.7283 || z > 0.7483) bad++ } END { exit bad > 0 }'
check "whole-body CoM stays at 0.60-0.625 m" \
  csv_awk "$csv" '{ z = $c["com_z"]; if (z < 0.60 || z > 0.625) bad++ } END { exit bad > 0 }'
worst=$(csv_awk "$csv" '$c["time_s"] >= 1.0 { e = ($c["f0_fz"] + $c["f1_fz"] - W) / W; if (e < 0) e = -e;
  if (e > m) m = e } END { printf "%.5f", m }')
echo "worst |Fz_right + Fz_left - weight| / weight after 1 s: $worst"
check "measured F/T vertical forces sum to the weight within 2 %" awk -v w="$worst" 'BEGIN { exit !(w < 0.02) }'
rtf=$(rtf_of "$dir/launch.log")
echo "lockstep real-time factor with the hold commander (200 Hz): $rtf"
check "real-time factor reported" test -n "$rtf"
echo "sim standing system test passed"
