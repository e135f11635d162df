#!/usr/bin/env bash
# Every topic type through a real recorder: walk_record_bench publishes deterministic samples of all
# types (1 per tick on the per-tick topics, three controllers' corrections, statuses, requests,
# replies, walk commands) and checks published == recorded per topic; then the official reader and
# Foxglove's decoder check every message field by field against the bench's formulas, and the CSV
# files of walk_export cell by cell.
source "$(dirname "$0")/record_lib.sh"
require_conformance_tools
work=$(mktemp -d)
check "published == recorded on every topic, recorder exits 0" walk_record_bench --duration 4 --rate 200 --out "$work"
walkctl topics >"$work/topics.txt"
check "walk_export writes CSV files" walk_export "$work/bench.mcap" "$work/csv"
check "every message equals the bench's sample; CSV cells equal the decoded fields" verify_recording \
  "$work/bench.mcap" --bench --recorder bench_recorder --csv "$work/csv" --topic-table "$work/topics.txt"
rm -rf "$work"
echo "record bench test passed"
