#!/usr/bin/env bash
# The chaos campaign's short seeded form (issue 13 item 1): one real-time walk on flat ground with five
# faults (SIGKILL, SIGSTOP/SIGCONT, walkctl disable/enable of the layers and the state publisher). The
# robot must walk on, no joint target may step by more than the limiter's cut, the recorder must drop
# nothing and /dev/shm must be clean afterwards.
source "$(dirname "$0")/lib.sh"
out=$(mktemp -d)
check "the campaign runs" python3 scripts/chaos.py --walks 1 --faults-per-walk 5 --seed 3 --sim-time-s 16 --out "$out"
cat "$out/summary.md"
python3 - "$out/walks.csv" <<'PY' || fail "chaos checks (numbers above)"
import csv, sys
walk = next(csv.DictReader(open(sys.argv[1])))
problems = []
if walk["fell"] != "False": problems.append("the robot fell at %s s" % walk["fell_at_s"])
if float(walk["largest_joint_step_rad"]) > float(walk["limiter_cut_rad"]) + 1e-9:
    problems.append("a joint target stepped %s rad (cut %s)" % (walk["largest_joint_step_rad"], walk["limiter_cut_rad"]))
if int(walk["recorder_dropped"]) != 0: problems.append("the recorder dropped %s" % walk["recorder_dropped"])
if int(walk["stale_shm_files"]) != 0: problems.append("%s stale /dev/shm files" % walk["stale_shm_files"])
print("\n".join("FAIL: " + p for p in problems) or "walked on; joint steps within the cut; no drops; /dev/shm clean")
sys.exit(1 if problems else 0)
PY
rm -rf "$out"
echo "chaos test passed"
