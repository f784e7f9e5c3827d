#!/usr/bin/env bash
# What the live monitor costs a Khepera trial: the embedded arena's trial in virtual
# time, alternately without the monitor and with it serving one client that takes
# every event (curl on /events), N times each; the trial's own numbers (commands,
# duration_s from --json) give its command rate.
#
#   bench/monitor_cost.sh [BUILD_DIR] [N]     # default build, 3
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${1:-$root/build}/apps/topocover"
n="${2:-3}"
arena="$root/datasets/arenas/khepera_box_cylinder.env"
work="$(mktemp -d)"
trap 'rm -rf "$work"; kill $(jobs -p) 2>/dev/null || true' EXIT
port=$((20000 + RANDOM % 20000))

trial() {  # off | on
  rm -f "$work/kh"
  "$bin" emulate --arena "$arena" --lockstep --client-timeout 0.05 --baud 115200 \
    --link "$work/kh" >/dev/null 2>&1 &
  local emulator=$!
  for _ in $(seq 100); do [[ -e "$work/kh" ]] && break; sleep 0.05; done
  local extra=()
  [[ "$1" == on ]] && extra=(--monitor-port "$port")
  "$bin" khepera --port "$work/kh" --baud 115200 --timeout 2 --retries 10 --json \
    "${extra[@]}" >"$work/summary.json" 2>/dev/null &
  local client=$!
  if [[ "$1" == on ]]; then
    for _ in $(seq 100); do curl -s -o /dev/null "http://127.0.0.1:$port/state" && break; sleep 0.01; done
    curl -sN "http://127.0.0.1:$port/events" >"$work/events.txt" 2>/dev/null &
  fi
  wait "$client"
  kill -INT "$emulator" 2>/dev/null || true
  wait "$emulator" 2>/dev/null || true
  python3 - "$work/summary.json" "$1" "$work/events.txt" <<'PY'
import json, os, sys
s = json.load(open(sys.argv[1]))
events = 0
if sys.argv[2] == "on" and os.path.exists(sys.argv[3]):
    events = sum(1 for line in open(sys.argv[3]) if line.startswith("data:"))
print(f"{sys.argv[2]:3s} {s['commands']:6d} commands in {s['duration_s']:6.3f} s: "
      f"{s['commands'] / s['duration_s']:8.0f} a second" +
      (f", {events} events to the client" if sys.argv[2] == "on" else ""))
PY
}

for _ in $(seq "$n"); do
  trial off
  trial on
done
