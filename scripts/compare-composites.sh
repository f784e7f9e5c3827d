#!/usr/bin/env bash
# The two composite methods on rendered trials with a known truth (docs/evaluation.md,
# "Measured: which composite to trust when"): an 87 s zigzag at 15 frames/s over the
# overhead arena's real background, on a 560 x 560 mm square arena (dx 80 mm),
# rendered plain and on cluttered floors (an occluder, floor features grey and red of
# the robot's grey, a shadow, an arm, light drift, all at once; a 30 mm tall robot,
# also in a shadow); each
# evaluated, and the truth's own C and L beside them; then the regression trials of
# datasets/trials, against their truths.
#   scripts/compare-composites.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/build/apps/topocover"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
printf 'units mm\nsize 560 560\norigin -280 -280\n' > "$work/square.env"
python3 - "$work/truth.csv" <<'PY'
import math, sys
# Strips 80 mm apart along y from -240 to 240, 40 mm/s, joined at alternate ends.
out = open(sys.argv[1], "w")
out.write("t_s,x_mm,y_mm,theta_rad\n")
t, x, y = 0.0, -240.0, -240.0
out.write("%.4f,%.4f,%.4f,%.6f\n" % (t, x, y, math.pi / 2))
def go(tx, ty):
    global t, x, y
    d = math.hypot(tx - x, ty - y); n = max(1, int(math.ceil(d / 0.4)))
    a = math.atan2(ty - y, tx - x); x0, y0 = x, y
    for k in range(1, n + 1):
        x = x0 + (tx - x0) * k / n; y = y0 + (ty - y0) * k / n; t += d / 40.0 / n
        out.write("%.4f,%.4f,%.4f,%.6f\n" % (t, x, y, a))
for s in range(7):
    go(-240 + 80 * s, 240 if s % 2 == 0 else -240)
    if s < 6: go(-240 + 80 * (s + 1), 240 if s % 2 == 0 else -240)
PY
"$bin" calibrate floor --points "$root/datasets/overhead-arena/calibrationPoints.xml" \
  --out "$work/floor.yml" >/dev/null
"$bin" metrics --truth "$work/truth.csv" --arena "$work/square.env" --dx-mm 80 --json \
  > "$work/truth.json"
shadow="--shadow-darkness 0.35 --shadow-offset-mm 12,8"
red="--distractor-colour 150,0,0"  # a red of the robot's grey (45)
declare -A extra=([plain]="" [occluded]="--occlusion-start 20 --occlusion 2"
                  [occluded1]="--occlusion-start 20 --occlusion 1"
                  [discs]="--distractors 4" [red_discs]="--distractors 4 $red"
                  [red_discs_grey]="--distractors 4 $red" [shadow]="$shadow"
                  [arm]="--arm-start 40 --arm 2" [drift]="--drift 0.2"
                  [cluttered]="--distractors 4 --occlusion-start 20 --occlusion 1 $shadow --drift 0.2"
                  [tall]="--robot-height-mm 30" [tall_shadow]="--robot-height-mm 30 $shadow")
variants=(plain occluded occluded1 discs red_discs red_discs_grey shadow arm drift cluttered
          tall tall_shadow)
for v in "${variants[@]}"; do
  evaluate_flags=""
  [[ $v == tall* ]] && evaluate_flags="--robot-height-mm 30"
  # The same video as red_discs, segmented by grey alone.
  [[ $v == red_discs_grey ]] && evaluate_flags="--appearance-chroma-threshold 0"
  "$bin" render --truth "$work/truth.csv" --floor "$work/floor.yml" \
    --background "$root/datasets/overhead-arena/background.png" ${extra[$v]} \
    --out "$work/$v.avi" >/dev/null
  "$bin" evaluate "$work/$v.avi" --floor "$work/floor.yml" --arena "$work/square.env" \
    --dx-mm 80 $evaluate_flags --out "$work/$v" --json > "$work/$v.json"
  echo "compare-composites: $v done" >&2
done
# The regression trials: rendered from their truths, evaluated with their logs.
for t in box_cylinder two_rooms pillars l_shape diagonal; do
  read -r arena truth fps < <(python3 -c "
import json, sys
m = json.load(open(sys.argv[1]))
x = [x for x in m['trials'] if x['name'] == sys.argv[2]][0]
print(x['arena'], x['truth'], x['render_fps'])" "$root/datasets/trials/manifest.json" "$t")
  arena="$root/$arena"
  "$bin" render --truth "$root/$truth" --floor "$work/floor.yml" --fps "$fps" \
    --background "$root/datasets/overhead-arena/background.png" --arena "$arena" \
    --out "$work/trial_$t.avi" >/dev/null
  "$bin" evaluate "$work/trial_$t.avi" --floor "$work/floor.yml" --arena "$arena" \
    --out "$work/trial_$t" --json > "$work/trial_$t.json"
  echo "compare-composites: trial $t done" >&2
done
python3 - "$work" "$root/datasets/trials/manifest.json" <<'PY'
import json, os, sys
w = sys.argv[1]
t = json.load(open(os.path.join(w, "truth.json")))
print("| video | lost frames | path composite C | appearance C | IoU | only path | only appearance |")
print("| --- | --- | --- | --- | --- | --- | --- |")
print("| truth | | %.2f%% | | | | |" % (100 * t["C"]))
names = {"plain": "noise, blur, flicker", "occluded": "a 2 s occlusion",
         "occluded1": "a 1 s occlusion", "discs": "4 static robot-sized discs (floor features)",
         "red_discs": "the discs red, of the robot's grey (two crossed by its rims)",
         "red_discs_grey": "the same, segmented by grey alone",
         "shadow": "a shadow moving with the robot (35%, 12 and 8 mm off)",
         "arm": "an arm reaching in for 2 s", "drift": "the light falling by 20%",
         "cluttered": "floor features, a 1 s occlusion, the shadow and the drift",
         "tall": "a robot 30 mm tall", "tall_shadow": "a robot 30 mm tall in the shadow"}
def row(name, j, truth_c):
    c, a = j["C"], j["composites"]["appearance"]["C"]
    iou = j["composites"]["iou"]
    # Of the union, the share each counts alone (from C, IoU and the coverable area).
    union = (c + a) / (1 + iou)
    print("| %s | %d | %.2f%% (%+.2f pp) | %.2f%% (%+.2f pp) | %.3f | %.2f pp | %.2f pp |" % (
        name, j["lost"], 100 * c, 100 * (c - truth_c), 100 * a, 100 * (a - truth_c), iou,
        100 * (union - a), 100 * (union - c)))
for v in names:
    row(names[v], json.load(open(os.path.join(w, v + ".json"))), t["C"])
print()
print("| regression trial | lost frames | path composite C | appearance C | IoU | only path | only appearance |")
print("| --- | --- | --- | --- | --- | --- | --- |")
m = json.load(open(sys.argv[2]))
for tr in m["trials"]:
    row(tr["name"], json.load(open(os.path.join(w, "trial_%s.json" % tr["name"]))), tr["C_truth"])
PY
