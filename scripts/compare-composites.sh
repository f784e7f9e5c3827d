#!/usr/bin/env bash
# The two composite methods on rendered trials with a known truth (docs/evaluation.md,
# "Measured: which composite to trust when"): an 87 s zigzag at 15 frames/s over the
# overhead arena's real background, on a 560 x 560 mm square arena (dx 80 mm),
# rendered plain, with a 2 s occlusion, and with 4 static robot-sized discs; each
# evaluated, and the truth's own C and L beside them.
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
declare -A extra=([plain]="" [occluded]="--occlusion-start 20 --occlusion 2"
                  [discs]="--distractors 4")
for v in plain occluded discs; do
  "$bin" render --truth "$work/truth.csv" --floor "$work/floor.yml" \
    --background "$root/datasets/overhead-arena/background.png" ${extra[$v]} \
    --out "$work/$v.avi" >/dev/null
  "$bin" evaluate "$work/$v.avi" --floor "$work/floor.yml" --arena "$work/square.env" \
    --dx-mm 80 --out "$work/$v" --json > "$work/$v.json"
done
python3 - "$work" <<'PY'
import json, os, sys
w = sys.argv[1]
t = json.load(open(os.path.join(w, "truth.json")))
print("| video | path composite C | appearance C | IoU | L (path) |")
print("| --- | --- | --- | --- | --- |")
print("| truth | %.2f%% | | | %.3f |" % (100 * t["C"], t["L"]))
names = {"plain": "noise, blur, flicker", "occluded": "the same with a 2 s occlusion",
         "discs": "the same with 4 static robot-sized discs"}
for v in ["plain", "occluded", "discs"]:
    j = json.load(open(os.path.join(w, v + ".json")))
    c, a = j["C"], j["composites"]["appearance"]["C"]
    print("| %s | %.2f%% (%+.2f pp) | %.2f%% (%+.2f pp) | %.3f | %.3f (%+.1f%%) |" % (
        names[v], 100 * c, 100 * (c - t["C"]), 100 * a, 100 * (a - t["C"]),
        j["composites"]["iou"], j["L"], 100 * (j["L"] / t["L"] - 1)))
    if v == "occluded":
        print("<!-- occluded: C_interval %s L_interval %s -->" % (j["C_interval"], j["L_interval"]))
PY
