#!/usr/bin/env bash
# `topocover batch --jobs 2` against `--jobs 1` on one manifest of 200 simulator runs
# (the ten dataset environments, the topological controller, seeds 1 to 20), in one
# run: each batch's own time (its summary line), their ratio, and whether the merged
# tables agree (but for the runs' times).
#   bench/batch_throughput.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${1:-$root/build}/apps/topocover"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
{
  echo "matrix:"
  echo "  kind: sim"
  echo "  planner: topological"
  echo "  seed: [$(seq -s ', ' 1 20)]"
  echo "  env:"
  for f in "$root"/datasets/environments/*.env; do echo "    - $f"; done
} > "$work/manifest.yml"
for jobs in 1 2; do
  "$bin" batch "$work/manifest.yml" --out "$work/jobs$jobs" --jobs "$jobs" 2>/dev/null \
    > "$work/summary$jobs.txt"
  "$bin" batch merge "$work/jobs$jobs" --out "$work/table$jobs.csv" >/dev/null
done
python3 - "$work" <<'PY'
import json, re, sys
work = sys.argv[1]
seconds = {}
for jobs in (1, 2):
    line = open(f"{work}/summary{jobs}.txt").read()
    runs = int(re.search(r"(\d+) runs", line).group(1))
    seconds[jobs] = float(re.search(r"\(([\d.]+) s\)", line).group(1))
    print(f"--jobs {jobs}: {runs} runs in {seconds[jobs]:.2f} s, {runs / seconds[jobs]:.1f} runs/s")
tables = []
for jobs in (1, 2):
    rows = json.load(open(f"{work}/table{jobs}.json"))
    for r in rows:
        r.pop("seconds")
    tables.append(rows)
print(f"throughput ratio {seconds[1] / seconds[2]:.2f}; tables identical: {tables[0] == tables[1]}")
PY
