#!/usr/bin/env bash
# Quick start, first command: set up and build if needed, then run the main job,
# the whole loop on the embedded arena (about a minute here):
#   1. `topocover emulate`: a simulated Khepera behind a pseudo-terminal, in virtual
#      time (the same trial on any host, as fast as the exchanges go), writing its
#      true path;
#   2. `topocover khepera`: the topological coverage controller drives it over the
#      serial link until coverage is complete (log: trial.jsonl; its report, with the
#      emulator's truth beside the robot's belief: trial/report.html);
#   3. `topocover render`: the overhead video of the trial through the real
#      overhead-arena camera (datasets/overhead-arena);
#   4. `topocover evaluate`: the video tracked, both composites, C and L (report.html);
#   5. C and L from the video printed beside the truth's.
#
#   scripts/demo.sh [OUT_DIR]     # default out/demo
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh" >&2
bin="${BUILD_DIR:-$root/build}/apps/topocover"
out="${1:-out/demo}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
arena="$root/datasets/arenas/khepera_box_cylinder.env"
start=$(date +%s)

echo "== 1-2. an emulated Khepera trial with the topological controller" >&2
rm -f "$out/khepera.pty"
"$bin" emulate --arena "$arena" --lockstep --baud 115200 --seed 1 \
  --link "$out/khepera.pty" --truth "$out/truth.csv" >/dev/null &
emulator=$!
trap 'kill -INT $emulator 2>/dev/null || true' EXIT
for _ in $(seq 100); do [[ -e "$out/khepera.pty" ]] && break; sleep 0.05; done
trial_status=0
"$bin" khepera --port "$out/khepera.pty" --baud 115200 --timeout 2 --retries 8 \
  --log "$out/trial.jsonl" --arena "$arena" --out "$out/trial" || trial_status=$?
kill -INT "$emulator"; wait "$emulator" 2>/dev/null || true
trap - EXIT
[[ $trial_status -eq 0 ]] || { echo "demo: the trial failed ($trial_status)" >&2; exit 1; }
# The trial's report with the emulator's truth beside the robot's belief.
"$bin" view "$out/trial/run.json" --truth "$out/truth.csv" --arena "$arena" \
  --out "$out/trial/report.html" >/dev/null

echo "== 3. its overhead video through the overhead-arena camera" >&2
"$bin" calibrate floor --points "$root/datasets/overhead-arena/calibrationPoints.xml" \
  --out "$out/floor.yml" >/dev/null
"$bin" render --truth "$out/truth.csv" --floor "$out/floor.yml" --fps 10 \
  --background "$root/datasets/overhead-arena/background.png" --arena "$arena" \
  --out "$out/trial.avi"

echo "== 4. the video evaluated" >&2
"$bin" evaluate "$out/trial.avi" --floor "$out/floor.yml" --arena "$arena" \
  --log "$out/trial.jsonl" --out "$out/evaluation" --json > "$out/video.json"
"$bin" metrics --truth "$out/truth.csv" --arena "$arena" --json > "$out/truth.json"

echo "== 5. C and L" >&2
python3 - "$out" "$(( $(date +%s) - start ))" <<'PY'
import json, sys
out, seconds = sys.argv[1], sys.argv[2]
v = json.load(open(out + "/video.json"))
t = json.load(open(out + "/truth.json"))
print("                    from the video   from the truth")
print("C                   %13.2f%%   %13.2f%%" % (100 * v["C"], 100 * t["C"]))
print("  interval (95%%)    %6.2f..%.2f%%" % (100 * v["C_interval"][0], 100 * v["C_interval"][1]))
print("L                   %14.3f   %14.3f" % (v["L"], t["L"]))
print("path ||Pa||         %11.0f mm   %11.0f mm   (encoders: %.0f mm)" %
      (v["path_length_mm"], t["path_length_mm"], v["encoder_path_mm"]))
print("minimal path ||Pm|| %11.0f mm" % v["minimal_path_mm"])
print("reports: %s/evaluation/report.html (the video's evaluation),\n"
      "         %s/trial/report.html (the trial: belief, map, link, truth)   (%s s in all)"
      % (out, out, seconds))
PY
