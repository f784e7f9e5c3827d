#!/usr/bin/env bash
# Coverage with each sensor type (laser, sonar, infra-red, the grid's ideal sectors)
# on the continuous floor: the batch of scripts/sensor-coverage.yml (each run
# `topocover sim --arena A --sensor S`), then its table (docs/results.md, "Coverage
# by sensor type"): C and L from the body's true path, contacts, per run and per
# sensor type.
#
#   scripts/sensor-coverage.sh            # prints the tables; the runs in a temporary folder
#   KEEP=dir scripts/sensor-coverage.sh   # keep each run's folder (run.json, heat_map.png, ...)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/build/apps/topocover"
[[ -x "$bin" ]] || { echo "sensor-coverage: build first (scripts/setup.sh)" >&2; exit 2; }
if [[ -n "${KEEP:-}" ]]; then
  work="$KEEP"
  mkdir -p "$work"
else
  work="$(mktemp -d)"
  trap 'rm -rf "$work"' EXIT
fi
"$bin" batch "$root/scripts/sensor-coverage.yml" --out "$work" --jobs 2 >&2 || true

python3 - "$work" <<'PY'
import glob, json, os, statistics, sys
runs = []
for f in glob.glob(os.path.join(sys.argv[1], "*", "run.done.json")):
    r = json.load(open(f))
    o, s = r["options"], r["summary"]
    runs.append((os.path.splitext(os.path.basename(o["arena"]))[0], o["sensor"], s))
failed = glob.glob(os.path.join(sys.argv[1], "*", "run.failed.json"))
sensors = ["laser", "sonar", "ir", "grid"]
arenas = sorted({a for a, _, _ in runs})
by = {(a, t): s for a, t, s in runs}
print("| floor | " + " | ".join("%s C / L / contacts" % t for t in sensors) + " |")
print("| --- |" + " --- |" * len(sensors))
for a in arenas:
    cells = []
    for t in sensors:
        s = by.get((a, t))
        cells.append("%.3f / %.3f / %d" % (s["C"], s["L"] or float("nan"), s["contacts"])
                     if s else "n/a")
    print("| %s | %s |" % (a, " | ".join(cells)))
print()
print("| sensor | runs | C median | C min | L median | L max | contacts, total | runs with C >= 0.95 |")
print("| --- | --- | --- | --- | --- | --- | --- | --- |")
for t in sensors:
    ss = [s for (a, u), s in by.items() if u == t]
    if not ss:
        continue
    c = [s["C"] for s in ss]
    l = [s["L"] for s in ss if s["L"] is not None]
    print("| %s | %d | %.3f | %.3f | %.3f | %.3f | %d | %d |" % (
        t, len(ss), statistics.median(c), min(c), statistics.median(l), max(l),
        sum(s["contacts"] for s in ss), sum(1 for x in c if x >= 0.95)))
if failed:
    print("\n%d runs failed: %s" % (len(failed), ", ".join(failed)), file=sys.stderr)
    sys.exit(1)
PY
