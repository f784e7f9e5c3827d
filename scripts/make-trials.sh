#!/usr/bin/env bash
# Regenerates the trial datasets of datasets/trials/ and their manifest, and prints
# the expected numbers before and after (docs/evaluation.md, "Regression trials").
# Run it when a change to the controller, the Khepera driver, the emulator, the
# renderer, the tracker or the metrics is meant to move the numbers:
#
#   scripts/make-trials.sh            # all five trials (about 3 minutes)
#   scripts/make-trials.sh pillars    # one
#   scripts/make-trials.sh --keep-runs # the same truths and logs, the numbers
#                                      # recomputed (a change to the renderer, the
#                                      # tracker or the metrics alone)
#
# Each trial: `topocover emulate` (virtual time, seeded) with `topocover khepera`
# on its pty; the truth (floor mm, every 10 ms of robot time) and the trial log's
# start, state and end records are kept; C and L from the truth; then the video is
# rendered through the overhead-arena camera and evaluated, and the video's C and L
# (what the regression test recomputes) go into the manifest beside the truth's.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh" >/dev/null
bin="$root/build/apps/topocover"
trials="$root/datasets/trials"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
keep_runs=0
if [[ "${1:-}" == "--keep-runs" ]]; then keep_runs=1; shift; fi
names=(box_cylinder two_rooms pillars l_shape diagonal)
[[ $# -gt 0 ]] && names=("$@")
manifest="$trials/manifest.json"
[[ -f "$manifest" ]] && cp "$manifest" "$work/before.json" || echo '{"trials": []}' > "$work/before.json"

"$bin" calibrate floor --points "$root/datasets/overhead-arena/calibrationPoints.xml" \
  --out "$work/floor.yml" >/dev/null
for name in "${names[@]}"; do
  arena="$root/datasets/arenas/khepera_$name.env"
  [[ -f "$arena" ]] || { echo "make-trials: no arena $arena" >&2; exit 2; }
  dir="$trials/$name"
  mkdir -p "$dir"
  if [[ $keep_runs -eq 1 ]]; then
    [[ -f "$dir/truth.csv" && -f "$dir/trial.jsonl" ]] ||
      { echo "make-trials: --keep-runs: no truth.csv and trial.jsonl in $dir" >&2; exit 2; }
    python3 -c 'import json,sys; m={t["name"]:t for t in json.load(open(sys.argv[1]))["trials"]}; print(json.dumps({"encoder_path_mm": m[sys.argv[2]]["encoder_path_mm"]}))' \
      "$manifest" "$name" > "$work/$name.summary.json"
  else
  echo "make-trials: $name: trial" >&2
  "$bin" emulate --arena "$arena" --lockstep --baud 115200 --seed 1 \
    --link "$work/kh" --truth "$dir/truth.csv" >/dev/null 2>&1 &
  emulator=$!
  for _ in $(seq 100); do [[ -e "$work/kh" ]] && break; sleep 0.05; done
  "$bin" khepera --port "$work/kh" --baud 115200 --timeout 2 --retries 8 \
    --log "$work/$name.jsonl" --json > "$work/$name.summary.json"
  kill -INT "$emulator"; wait "$emulator" || true
  rm -f "$work/kh"
  grep -v -e '"type":"exchange"' -e '"type":"sample"' "$work/$name.jsonl" > "$dir/trial.jsonl"
  fi
  echo "make-trials: $name: render and evaluate" >&2
  "$bin" metrics --truth "$dir/truth.csv" --arena "$arena" --json > "$work/$name.truth.json"
  "$bin" render --truth "$dir/truth.csv" --floor "$work/floor.yml" --fps 10 \
    --background "$root/datasets/overhead-arena/background.png" --arena "$arena" \
    --out "$work/$name.avi" >/dev/null
  "$bin" evaluate "$work/$name.avi" --floor "$work/floor.yml" --arena "$arena" \
    --log "$dir/trial.jsonl" --out "$work/$name.eval" --json > "$work/$name.video.json"
done

python3 - "$work" "$manifest" "${names[@]}" <<'PY'
import json, sys, os
work, manifest, names = sys.argv[1], sys.argv[2], sys.argv[3:]
before = {t["name"]: t for t in json.load(open(os.path.join(work, "before.json")))["trials"]}
after = dict(before)
for n in names:
    truth = json.load(open(os.path.join(work, n + ".truth.json")))
    video = json.load(open(os.path.join(work, n + ".video.json")))
    summary = json.load(open(os.path.join(work, n + ".summary.json")))
    after[n] = {
        "name": n,
        "arena": "datasets/arenas/khepera_%s.env" % n,
        "truth": "datasets/trials/%s/truth.csv" % n,
        "log": "datasets/trials/%s/trial.jsonl" % n,
        "render_fps": 10,
        "C_truth": round(truth["C"], 5), "L_truth": round(truth["L"], 5),
        "C": round(video["C"], 5), "L": round(video["L"], 5),
        "encoder_path_mm": round(summary["encoder_path_mm"], 1),
        "tolerance": {"C_abs": 0.005, "L_rel": 0.02},
    }
order = [n for n in ["box_cylinder", "two_rooms", "pillars", "l_shape", "diagonal"] if n in after]
order += sorted(set(after) - set(order))
json.dump({"about": "Expected C and L of each trial's rendered video (C, L) and of its truth "
           "(C_truth, L_truth); tolerance: C within C_abs, L within L_rel of L. "
           "Regenerate: scripts/make-trials.sh", "trials": [after[n] for n in order]},
          open(manifest, "w"), indent=2)
print("| trial | C before | C after | L before | L after | C truth | L truth |")
print("| --- | --- | --- | --- | --- | --- | --- |")
for n in order:
    b, a = before.get(n, {}), after[n]
    f = lambda d, k: "%.4f" % d[k] if k in d else "-"
    print("| %s | %s | %s | %s | %s | %s | %s |" % (n, f(b, "C"), f(a, "C"), f(b, "L"), f(a, "L"),
                                                   f(a, "C_truth"), f(a, "L_truth")))
PY
