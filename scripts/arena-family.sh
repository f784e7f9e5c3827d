#!/usr/bin/env bash
# The controller on the generated arena family (docs/khepera.md, "Generated arenas"):
# `topocover env --random-arena SEED` for seeds 1 to N (default 40), each run by the
# floor robot carrying the Khepera's infra-red sensors (`topocover sim --arena A
# --sensor ir`, the Khepera trials' settings), or with EMULATE=1 as an emulated Khepera
# trial in virtual time (`topocover emulate --lockstep` + `topocover khepera`, C and L
# from the emulator's truth by `topocover metrics`). Prints the table and the share of
# arenas meeting C >= 0.95 and L <= 1.2.
#
#   scripts/arena-family.sh            # 40 arenas, the floor robot (about a minute)
#   EMULATE=1 scripts/arena-family.sh  # the emulated Khepera (a few minutes)
#   KEEP=dir scripts/arena-family.sh 10
#   EMULATE=1 KHEPERA_ARGS="--wall-gap 4" scripts/arena-family.sh  # more flags for `topocover khepera`
#   SIM_ARGS="--wall-gap 3" scripts/arena-family.sh  # more flags for `topocover sim`
#   ORACLE=1 scripts/arena-family.sh   # the known-map boustrophedon (`topocover floor-oracle`)
#   ORACLE=1 ORACLE_ARGS="--strip-angle-deg 0 45 90 135" scripts/arena-family.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/build/apps/topocover"
[[ -x "$bin" ]] || { echo "arena-family: build first (scripts/setup.sh)" >&2; exit 2; }
n="${1:-40}"
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "arena-family: N must be a whole number, got '$n'" >&2; exit 2; }
if [[ -n "${KEEP:-}" ]]; then
  work="$KEEP"
  mkdir -p "$work"
else
  work="$(mktemp -d)"
  trap 'rm -rf "$work"' EXIT
fi

run() {  # seed
  local dir="$work/arena_$1"
  mkdir -p "$dir"
  "$bin" env --random-arena "$1" > "$dir/arena.env"
  if [[ -n "${ORACLE:-}" ]]; then
    "$bin" floor-oracle --arena "$dir/arena.env" --json ${ORACLE_ARGS:-} > "$dir/metrics.json" || true
  elif [[ -n "${EMULATE:-}" ]]; then
    "$bin" emulate --arena "$dir/arena.env" --lockstep --baud 115200 --seed 1 \
      --link "$dir/kh" --truth "$dir/truth.csv" >/dev/null 2>&1 &
    local emulator=$!
    for _ in $(seq 100); do [[ -e "$dir/kh" ]] && break; sleep 0.05; done
    "$bin" khepera --port "$dir/kh" --baud 115200 --timeout 2 --retries 10 \
      --log "$dir/trial.jsonl" --json ${KHEPERA_ARGS:-} > "$dir/summary.json" || true
    kill -INT "$emulator"; wait "$emulator" || true
    "$bin" metrics --truth "$dir/truth.csv" --arena "$dir/arena.env" --json > "$dir/metrics.json" || true
  else
    "$bin" sim --arena "$dir/arena.env" --sensor ir --json ${SIM_ARGS:-} > "$dir/metrics.json" || true
  fi
  # The known-map reference with the strips the controller lays (north, its start
  # heading) and its strip ends' 3 mm gap.
  [[ -n "${ORACLE:-}" ]] ||
    "$bin" floor-oracle --arena "$dir/arena.env" --json > "$dir/oracle.json" || true
  echo "arena-family: seed $1 done" >&2
}

for ((s = 1; s <= n; s += 2)); do
  run "$s" &
  [[ $((s + 1)) -le $n ]] && run $((s + 1)) &
  wait
done

python3 - "$root/scripts" "$work" "$n" <<'PY'
import statistics, sys
sys.path.insert(0, sys.argv[1])
import arena_runs
work, n = sys.argv[2], int(sys.argv[3])
print("| seed | kind | C | L | contacts | ended | oracle C | oracle L |")
print("| --- | --- | --- | --- | --- | --- | --- | --- |")
rows, ratios, bands = [], [], {"bands": [], "oracle_bands": []}
parts, truth_mm = {"parts": [], "oracle_parts": []}, []
fmt = lambda v: "n/a" if v is None else "%.3f" % v
for s in range(1, n + 1):
    try:
        r = arena_runs.read_run(work, s)
    except arena_runs.RunError as e:  # the table goes on; the run is named
        print("| %d | | n/a | n/a | n/a | %s | | |" % (s, e)); continue
    if r is None or r["C"] is None:
        print("| %d | %s | n/a | n/a | n/a | no metrics | | |" % (s, r["kind"] if r else "")); continue
    if r["oracle_C"]:
        ratios.append(r["C"] / r["oracle_C"])
    contacts = r["contacts"] if r["contacts"] is not None else -1
    rows.append((r["kind"], r["C"], r["L"], contacts))
    bands["bands"].append(r["bands"]); bands["oracle_bands"].append(r["oracle_bands"])
    parts["parts"].append(r["parts"]); parts["oracle_parts"].append(r["oracle_parts"])
    truth_mm.append(r["path_mm"])
    print("| %d | %s | %.3f | %s | %d | %s | %s | %s |" % (s, r["kind"], r["C"], fmt(r["L"]),
          contacts, r["reason"] or "?", fmt(r["oracle_C"]), fmt(r["oracle_L"])))
print()
goal = sum(1 for _, c, l, _ in rows if arena_runs.meets_goal(c, l))
print("%d of %d arenas meet %s; median C %.3f, median L %.3f, contacts %d" % (
    goal, len(rows), arena_runs.GOAL, statistics.median(r[1] for r in rows),
    statistics.median(r[2] for r in rows if r[2] is not None), sum(r[3] for r in rows)))
if ratios:
    print("C over the known-map oracle's (strips north, 3 mm gap): median %.3f, %.3f to %.3f" % (
        statistics.median(ratios), min(ratios), max(ratios)))
for key, who in (("bands", "the runs"), ("oracle_bands", "the oracle")):
    got = [b for b in bands[key] if b is not None]
    if len(got) == len(rows) and got:
        print("uncovered floor by distance from the walls, summed over %s: %s" % (who, ", ".join(
            "%.0f mm^2 %s" % (sum(b[k][2] for b in got), ("at %g to %g mm" % got[0][k][:2])
                              if got[0][k][1] is not None else "beyond %g mm" % got[0][k][0])
            for k in range(len(got[0])))))
# The path by part (docs/metrics.md, "The controller's path by part"), summed.
for key, who in (("parts", "the runs"), ("oracle_parts", "the oracle")):
    got = [p for p in parts[key] if p is not None]
    if len(got) == len(rows) and got:
        total = sum(p["total"] for p in got)
        names = sorted((k for k in got[0] if k != "total"), key=lambda k: -sum(p[k] for p in got))
        print("path by part, summed over %s: %.1f m; %s" % (who, total / 1000, ", ".join(
            "%s %.1f m (%.1f%%)" % (k, sum(p[k] for p in got) / 1000, 100 * sum(p[k] for p in got) / total)
            for k in names if sum(p[k] for p in got) > 0)))
if truth_mm and all(t is not None for t in truth_mm):
    print("true path, summed over the runs: %.1f m" % (sum(truth_mm) / 1000))
print()
print("| kind | arenas | median C | min C | median L | meeting the goal |")
print("| --- | --- | --- | --- | --- | --- |")
for k in ["convex", "concave", "regular", "boxes", "passage"]:
    rk = [r for r in rows if r[0] == k]
    if not rk: continue
    print("| %s | %d | %.3f | %.3f | %.3f | %d |" % (k, len(rk), statistics.median(r[1] for r in rk),
          min(r[1] for r in rk), statistics.median(r[2] for r in rk if r[2] is not None),
          sum(1 for r in rk if arena_runs.meets_goal(r[1], r[2]))))
PY
