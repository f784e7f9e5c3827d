#!/usr/bin/env bash
# Khepera coverage trials in virtual time over arenas and seeds, as a table
# (docs/khepera.md, "Measured"). Each trial: `topocover emulate --lockstep` on a pty,
# `topocover khepera` on it, C and L from the truth by `topocover metrics`. A trial
# gives the same numbers on any host, so two run at once.
#
#   scripts/khepera-trials.sh                      # the arenas of datasets/arenas, seeds 1-5
#   SEEDS="1 2" scripts/khepera-trials.sh khepera_l_shape
#   KEEP=dir scripts/khepera-trials.sh             # keep each trial's files in dir
#   KHEPERA_ARGS="--wall-gap 4" scripts/khepera-trials.sh  # more flags for `topocover khepera`
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/build/apps/topocover"
[[ -x "$bin" ]] || { echo "khepera-trials: build first (scripts/setup.sh)" >&2; exit 2; }
seeds=(${SEEDS:-1 2 3 4 5})
names=(khepera_box_cylinder khepera_two_rooms khepera_l_shape khepera_pillars khepera_diagonal khepera_post)
[[ $# -gt 0 ]] && names=("$@")
if [[ -n "${KEEP:-}" ]]; then
  work="$KEEP"
  mkdir -p "$work"
else
  work="$(mktemp -d)"
  trap 'rm -rf "$work"' EXIT
fi

trial() {  # name seed
  local arena="$root/datasets/arenas/$1.env" dir="$work/$1.$2"
  [[ -f "$arena" ]] || { echo "khepera-trials: no arena $arena" >&2; return 2; }
  mkdir -p "$dir"
  "$bin" emulate --arena "$arena" --lockstep --baud 115200 --seed "$2" \
    --link "$dir/kh" --truth "$dir/truth.csv" >/dev/null 2>&1 &
  local emulator=$!
  for _ in $(seq 100); do [[ -e "$dir/kh" ]] && break; sleep 0.05; done
  local t0=$SECONDS
  "$bin" khepera --port "$dir/kh" --baud 115200 --timeout 2 --retries 10 \
    --log "$dir/trial.jsonl" --json ${KHEPERA_ARGS:-} > "$dir/summary.json" || true
  kill -INT "$emulator"; wait "$emulator" || true
  "$bin" metrics --truth "$dir/truth.csv" --arena "$arena" --json > "$dir/metrics.json"
  echo "khepera-trials: $1 seed $2 done" >&2
}

jobs=()
for name in "${names[@]}"; do for seed in "${seeds[@]}"; do jobs+=("$name $seed"); done; done
for ((k = 0; k < ${#jobs[@]}; k += 2)); do
  trial ${jobs[k]} &
  [[ $((k + 1)) -lt ${#jobs[@]} ]] && trial ${jobs[k + 1]} &
  wait
done

python3 - "$work" "${names[@]}" -- "${seeds[@]}" <<'PY'
import json, os, statistics, sys
work = sys.argv[1]
i = sys.argv.index("--")
names, seeds = sys.argv[2:i], sys.argv[i + 1:]
print("| arena | seed | C | L | contacts | robot time, s | wall, s | ended |")
print("| --- | --- | --- | --- | --- | --- | --- | --- |")
spread = {}
for n in names:
    for s in seeds:
        d = os.path.join(work, "%s.%s" % (n, s))
        m = json.load(open(os.path.join(d, "metrics.json")))
        lines = open(os.path.join(d, "trial.jsonl")).read().splitlines()
        end = json.loads(lines[-1])
        truth = open(os.path.join(d, "truth.csv")).read().splitlines()
        robot_s = float(truth[-1].split(",")[0])
        spread.setdefault(n, []).append((m["C"], m["L"]))
        print("| %s | %s | %.4f | %.4f | %d | %.1f | %.1f | %s |" % (
            n, s, m["C"], m["L"], end.get("contacts", -1), robot_s,
            end.get("duration_s", 0), end.get("reason", "?")))
print()
print("| arena | seeds | C median | C min to max | L median | L min to max |")
print("| --- | --- | --- | --- | --- | --- |")
for n in names:
    c = [v[0] for v in spread[n]]; l = [v[1] for v in spread[n]]
    print("| %s | %d | %.4f | %.4f to %.4f | %.4f | %.4f to %.4f |" % (
        n, len(c), statistics.median(c), min(c), max(c), statistics.median(l), min(l), max(l)))
PY
