#!/usr/bin/env bash
# Quick start, second command: set up and build if needed, then run every test.
# Extra arguments go to ctest (for instance `-L regression` or `-R gridworld`).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
cd "${BUILD_DIR:-$root/build}"
exec ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" "$@"
