#!/usr/bin/env bash
# The known-map reference (`topocover floor-oracle`) on the arenas of datasets/arenas
# and on the generated family (`topocover env --random-arena SEED`, seeds 1 to N,
# default 40), for gaps of 0, 3 and 8 mm, with the controller's strips (north) and
# with the best of twelve directions (docs/khepera.md, "What a known map reaches").
# Prints one table per set: C and L per arena and configuration, and how many meet
# C >= 0.95 and L <= 1.2. About a minute and a half on two cores.
#
#   scripts/oracle-arenas.sh        # datasets/arenas and 40 generated arenas
#   scripts/oracle-arenas.sh 10     # 10 generated arenas
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/build/apps/topocover"
[[ -x "$bin" ]] || { echo "oracle-arenas: build first (scripts/setup.sh)" >&2; exit 2; }
n="${1:-40}"
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "oracle-arenas: N must be a whole number, got '$n'" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
angles="0 15 30 45 60 75 90 105 120 135 150 165"
configs=("0 north|--gap-mm 0" "0 best|--gap-mm 0 --strip-angle-deg $angles"
         "3 north|--gap-mm 3" "3 best|--gap-mm 3 --strip-angle-deg $angles"
         "8 north|--gap-mm 8" "8 best|--gap-mm 8 --strip-angle-deg $angles")

arenas=()
for f in "$root"/datasets/arenas/*.env; do arenas+=("$(basename "$f" .env)|$f"); done
for ((s = 1; s <= n; s++)); do
  "$bin" env --random-arena "$s" > "$work/arena_$s.env"
  arenas+=("arena_$s|$work/arena_$s.env")
done

one() {  # name file config-index
  local name="${1}" file="${2}" k="${3}"
  local args="${configs[k]#*|}"
  # shellcheck disable=SC2086
  "$bin" floor-oracle --arena "$file" --json $args > "$work/$name.$k.json" ||
    echo "oracle-arenas: floor-oracle failed on $file ($args)" >&2
}
jobs=()
for a in "${arenas[@]}"; do for k in "${!configs[@]}"; do jobs+=("${a%%|*} ${a#*|} $k"); done; done
for ((i = 0; i < ${#jobs[@]}; i += 2)); do
  one ${jobs[i]} &
  [[ $((i + 1)) -lt ${#jobs[@]} ]] && one ${jobs[i + 1]} &
  wait
done

labels=()
for c in "${configs[@]}"; do labels+=("${c%%|*}"); done
names=()
for a in "${arenas[@]}"; do names+=("${a%%|*}"); done
python3 - "$work" "${#configs[@]}" "${labels[@]}" -- "${names[@]}" <<'PY'
import functools, json, os, statistics, sys
work, nc = sys.argv[1], int(sys.argv[2])
labels = sys.argv[3:3 + nc]
names = sys.argv[sys.argv.index("--") + 1:]

@functools.lru_cache(maxsize=None)  # each run's JSON read once
def load(name, k):
    try:
        return json.load(open(os.path.join(work, "%s.%d.json" % (name, k))))
    except (OSError, ValueError):
        return None

def meets(j):  # as floor-oracle's JSON says, by its goal
    return j is not None and j["meets_goal"]

head = "| arena | " + " | ".join("gap %s mm, strips %s: C / L" % tuple(l.split()) for l in labels) + " |"
for title, group in (("datasets/arenas", [x for x in names if not x.startswith("arena_")]),
                     ("generated", [x for x in names if x.startswith("arena_")])):
    print("%s:\n" % title)
    print(head)
    print("|" + " --- |" * (nc + 1))
    for name in group:
        cells = []
        for k in range(nc):
            j = load(name, k)
            cells.append("n/a" if j is None else "%.3f / %.3f%s (%g deg)" % (
                j["C"], j["L"], " *" if meets(j) else "", j["strip_angle_deg"]))
        print("| %s | %s |" % (name, " | ".join(cells)))
    def med(k, key):
        v = [load(x, k)[key] for x in group if load(x, k) is not None and load(x, k)[key] is not None]
        return statistics.median(v) if v else float("nan")
    print("| median | %s |" % " | ".join("%.3f / %.3f" % (med(k, "C"), med(k, "L")) for k in range(nc)))
    goal = next((load(x, 0)["goal"] for x in group if load(x, 0) is not None), None)
    said = "C >= %g and L <= %g" % (goal["C"], goal["L"]) if goal else "the goal"
    counts = ["%d of %d" % (sum(meets(load(x, k)) for x in group), len(group)) for k in range(nc)]
    print("| meeting %s (*) | %s |" % (said, " | ".join(counts)))
    print()
PY
