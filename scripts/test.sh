#!/usr/bin/env bash
# Quick start, second command: set up and build if needed, then run every test, in
# two build trees (docs/building.md):
#   build/       Release: the timed tests and the tests of the topocover command
#                (CTest labels timed, command)
#   build-asan/  AddressSanitizer + UndefinedBehaviorSanitizer, at -O0 with assertions
#                on: the unit tests and the fuzz corpora replayed (label unit)
# Extra arguments go to both ctest runs (for instance `-L regression` or `-R gridworld`).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
release="${BUILD_DIR:-$root/build}"
asan="${ASAN_BUILD_DIR:-$root/build-asan}"
jobs=$(nproc 2>/dev/null || echo 2)

BUILD_DIR="$release" CMAKE_ARGS="-DTOPOCOVER_TESTS=timed;command ${CMAKE_ARGS:-}" \
  "$root/scripts/setup.sh"
BUILD_DIR="$asan" WEB_TOOLS_DIR="$release/web-tools" \
  CMAKE_ARGS="-DTOPOCOVER_SANITIZE=ON -DCMAKE_CXX_FLAGS_RELEASE=-O0 -DTOPOCOVER_TESTS=unit
              -DTOPOCOVER_BUILD_COMMAND=OFF -DTOPOCOVER_BUILD_BENCH=OFF
              -DTOPOCOVER_UPLOT_DIR=$release/web-tools/node_modules/uplot" \
  "$root/scripts/setup.sh"

status=0
echo "test: the timed and command tests in $release" >&2
(cd "$release" && ctest --output-on-failure -j "$jobs" -LE unit "$@") || status=$?
echo "test: the unit tests under AddressSanitizer + UndefinedBehaviorSanitizer in $asan" >&2
(cd "$asan" && ctest --output-on-failure -j "$jobs" "$@") || status=$?
exit "$status"
