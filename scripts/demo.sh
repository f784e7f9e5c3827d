#!/usr/bin/env bash
# Quick start, first command: set up and build if needed, then run the main job
# on the embedded default environment. Extra arguments go to `topocover sim`.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh" >&2
exec "${BUILD_DIR:-$root/build}/apps/topocover" sim "$@"
