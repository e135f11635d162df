#!/usr/bin/env bash
# The course campaign's tools through the real processes (issue 10, item 3):
#  1. scripts/course_gen.py: a seed always gives the same course, another seed another one, and every
#     obstacle of seeds 1-50 is in the stated range;
#  2. scripts/courses.py: one short course, two configurations, run in parallel domains in lockstep:
#     a progress line per run, summary.csv with one row per run, summary.md with a row per configuration.
#     (Runs in domains WALK_DOMAIN_ID and WALK_DOMAIN_ID + 1.)
# Whether the robot crosses is not asserted here (docs/decisions.md has the campaign's numbers).
source "$(dirname "$0")/lib.sh"
dir=$(mktemp -d)
python3 scripts/course_gen.py 7 "$dir/a.yaml" && python3 scripts/course_gen.py 7 "$dir/b.yaml" && \
  python3 scripts/course_gen.py 8 "$dir/c.yaml"
check "a seed gives the same course" cmp -s "$dir/a.yaml" "$dir/b.yaml"
differ() { ! cmp -s "$1" "$2"; }
check "another seed another course" differ "$dir/a.yaml" "$dir/c.yaml"
check "every obstacle of seeds 1-50 is in the paper's range" python3 - <<'PY'
import sys
sys.path.insert(0, "scripts")
import course_gen
for seed in range(1, 51):
    course = course_gen.generate(seed)
    assert 1 <= len(course["obstacles"]) <= 2, seed
    for o in course["obstacles"]:
        assert 0.45 <= o["x_m"] <= 2.2 and abs(abs(o["y_m"]) - 0.0975) < 1e-9, (seed, o)
        if o["kind"] == "board":
            assert 0.005 <= o["height_m"] <= 0.02, (seed, o)
        else:
            assert 7.0 <= o["slope_deg"] <= 12.0 and 0.01 <= o["height_m"] <= 0.025, (seed, o)
PY
out=$(python3 scripts/courses.py --courses 1 --first-seed 3 --configs all_on,all_off --sim-time-s 4 \
  --jobs 2 --out "$dir/campaign" 2>&1) || { echo "$out"; fail "courses.py ran"; }
echo "$out"
check "a progress line per run" test "$(grep -c '^course 1/1 (' <<<"$out")" -eq 2
check "a walk cut short is not called crossed" test "$(grep -c 'still walking when the run ended' <<<"$out")" -eq 2
check "summary.csv has a row per run" test "$(tail -n +2 "$dir/campaign/summary.csv" | wc -l)" -eq 2
check "summary.md has a row per configuration" test "$(grep -cE '^\| (all_on|all_off) \|' "$dir/campaign/summary.md")" -eq 2
check "the recordings are not kept" test ! -e "$dir/campaign/course_003/all_on"
rm -rf "$dir"
echo "courses campaign test passed"
