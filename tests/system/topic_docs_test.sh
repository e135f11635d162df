#!/usr/bin/env bash
# docs/topics.md's table is the topic table (walk_interfaces/topics.hpp), as `walkctl topics` prints it:
# the same topics, in the same order, with the same type and QoS profile. No DDS work.
source "$(dirname "$0")/lib.sh"
table=$(walkctl topics) || fail "walkctl topics"
check "docs/topics.md lists every topic with its type and QoS profile, in the table's order" \
  python3 - docs/topics.md "$table" <<'PY'
import re, sys
doc = [l for l in open(sys.argv[1]) if re.match(r"\| `walk/", l)]
rows = []
for line in doc:
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    topic = cells[0].strip("`")
    type_name = re.match(r"`([\w:]+)`", cells[1]).group(1)
    rows.append((topic, type_name, cells[2]))
table = []
for line in sys.argv[2].splitlines():
    topic, type_name, delivery = re.match(r"(\S+)\s+(\S+)\s+(.+)$", line).groups()
    table.append((topic, type_name.replace("walk::msg::", ""), delivery.strip()))
for a, b in zip(rows, table):
    if a != b:
        print("docs/topics.md:", a, "\n walkctl topics:", b)
if len(rows) != len(table):
    print("docs/topics.md has", len(rows), "topics, the table", len(table))
sys.exit(0 if rows == table else 1)
PY
echo "topic docs test passed"
