"""Whether two merged batch tables (topocover batch merge's JSON) hold the same runs
with the same values, but for the runs' times.

    python3 same_tables.py EXPECTED.json ACTUAL.json WHAT [RUNS]

WHAT names the second table in the messages; RUNS, when given, is the number of runs
the first must have."""
import json
import sys

tables = []
for path in sys.argv[1:3]:
    rows = json.load(open(path))
    for r in rows:
        r.pop("seconds")
    tables.append(rows)
what = sys.argv[3]
if len(sys.argv) > 4 and len(tables[0]) != int(sys.argv[4]):
    sys.exit(f"{len(tables[0])} runs in the local table, expected {sys.argv[4]}")
if tables[0] != tables[1]:
    sys.exit(f"the table {what} differs from the local batch's")
print(f"the table of {len(tables[1])} runs {what} equals the local batch's")
