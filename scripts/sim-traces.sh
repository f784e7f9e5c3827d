#!/usr/bin/env bash
# The topological controller's run.json traces from `topocover sim`, as SHA-256
# sums: every environment and floor plan of datasets/ (the Khepera arenas are
# scripts/khepera-trials.sh's) and the random worlds 1-50
# (`topocover env --random`). Compared against the recorded set
# tests/controller/traces/sim.sha256, so a change to the controller that is meant
# to keep its behaviour shows it did, byte for byte.
#
#   scripts/sim-traces.sh BIN            # compare (exit 1 on any difference)
#   scripts/sim-traces.sh BIN --record   # write the recorded set anew
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${1:?usage: sim-traces.sh TOPOCOVER [--record]}"
record="${2:-}"
recorded="$root/tests/controller/traces/sim.sha256"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$root"  # run.json names its input as given: paths relative to the root

run() {  # name, then sim's input flags
  local name="$1"
  shift
  "$bin" sim "$@" --out "$work/$name" >/dev/null
  echo "$(sha256sum < "$work/$name/run.json" | cut -d' ' -f1)  $name"
}

{
  for f in datasets/environments/*.env; do
    run "$(basename "$f" .env)" --env "$f"
  done
  for f in datasets/floorplans/*.png; do
    run "$(basename "$f" .png)" --map "$f"
  done
  mkdir -p "$work/random"
  for seed in $(seq 1 50); do
    "$bin" env --random "$seed" > "$work/random/random_$seed.env"
    # The same path on every machine: the file is read from a fixed name.
    cp "$work/random/random_$seed.env" "$work/world.env"
    (cd "$work" && run "random_$seed" --env world.env)
  done
} > "$work/now.sha256"

if [[ "$record" == "--record" ]]; then
  cp "$work/now.sha256" "$recorded"
  echo "sim-traces: recorded $(wc -l < "$recorded") traces in $recorded"
  exit 0
fi
if ! diff "$recorded" "$work/now.sha256" > "$work/diff"; then
  echo "sim-traces: run.json differs from the recorded set for:" >&2
  grep '^>' "$work/diff" | awk '{print "  " $3}' >&2
  exit 1
fi
echo "sim-traces: $(wc -l < "$recorded") traces identical to the recorded set"
