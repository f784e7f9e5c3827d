#!/usr/bin/env bash
# `topocover evaluate` end to end against decoding the same video alone, in one run:
# the regression trial box_cylinder's truth rendered at 10 frames/s (640 x 480 MJPG,
# through the overhead-arena camera), then its decode-only rate (Google Benchmark,
# bench_evaluation's BM_DecodeFile) and evaluate's wall time, and their ratio.
#   bench/evaluate_throughput.sh [ROUNDS]     (default 3)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/build/apps/topocover"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
arena="$root/datasets/arenas/khepera_box_cylinder.env"
"$bin" calibrate floor --points "$root/datasets/overhead-arena/calibrationPoints.xml" \
  --out "$work/floor.yml" >/dev/null
"$bin" render --truth "$root/datasets/trials/box_cylinder/truth.csv" --floor "$work/floor.yml" \
  --background "$root/datasets/overhead-arena/background.png" --arena "$arena" --fps 10 \
  --out "$work/trial.avi" >/dev/null
# Rounds of decode-then-evaluate, each round's ratio from its own pair (this machine's
# speed drifts between runs); the median ratio is the result.
rounds="${1:-3}"
ratios=()
for round in $(seq "$rounds"); do
  decode=$(TOPOCOVER_BENCH_VIDEO="$work/trial.avi" "$root/build/bench/bench_evaluation" \
    --benchmark_filter=BM_DecodeFile --benchmark_format=json |
    python3 -c 'import json,sys; print(json.load(sys.stdin)["benchmarks"][0]["frames_per_s"])')
  t0=$(date +%s.%N)
  "$bin" evaluate "$work/trial.avi" --floor "$work/floor.yml" --arena "$arena" \
    --out "$work/eval" --json > "$work/metrics.json"
  t1=$(date +%s.%N)
  ratios+=("$(python3 - "$work/metrics.json" "$decode" "$t0" "$t1" "$round" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
decode, t0, t1 = float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
rate = m["frames"] / (t1 - t0)
print("round %s: frames %d; decode only %.0f frames/s; evaluate %.1f s, %.0f frames/s; "
      "ratio %.3f" % (sys.argv[5], m["frames"], decode, t1 - t0, rate, rate / decode),
      file=sys.stderr)
print("%.3f" % (rate / decode))
PY
)")
done
printf '%s\n' "${ratios[@]}" | sort -n |
  awk '{r[NR] = $1} END {printf "median ratio %.3f of %d rounds\n", r[int((NR + 1) / 2)], NR}'
