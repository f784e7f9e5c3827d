#!/usr/bin/env bash
# Runs one fuzz target under libFuzzer for a while, everything built with clang,
# AddressSanitizer and UndefinedBehaviorSanitizer (build-fuzz/), on a copy of its
# corpus (tests/fuzz/corpus/TARGET); prints libFuzzer's last status line. New inputs
# it finds stay in build-fuzz/corpus/TARGET; a crash leaves crash-* there, which
# becomes a corpus file (a regression test) once fixed.
#   scripts/fuzz.sh TARGET [SECONDS]     (targets: tests/fuzz/CMakeLists.txt)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
target="${1:?usage: scripts/fuzz.sh TARGET [SECONDS]}"
seconds="${2:-600}"
build="$root/build-fuzz"
if [[ ! -d "$root/tests/fuzz/corpus/$target" ]]; then
  echo "fuzz: no target '$target' (see tests/fuzz/corpus/)" >&2
  exit 2
fi
if [[ ! -f "$build/build.ninja" ]]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DTOPOCOVER_FUZZ=ON -DTOPOCOVER_BUILD_TESTS=OFF -DTOPOCOVER_BUILD_BENCH=OFF \
    -DTOPOCOVER_UPLOT_DIR="$root/build/web-tools/node_modules/uplot" >/dev/null
fi
cmake --build "$build" --target "fuzz_$target" >/dev/null
corpus="$build/corpus/$target"
mkdir -p "$corpus"
cp -n "$root/tests/fuzz/corpus/$target/"* "$corpus/" 2>/dev/null || true
cd "$build"
# OpenCV allocates an image as its header states, up to OPENCV_IO_MAX_IMAGE_PIXELS
# (1 Gpx by default: 3 GB for colour, past libFuzzer's 2 GB limit, from a header of a
# few bytes); the runs cap it as a user can (docs/fuzzing.md).
OPENCV_IO_MAX_IMAGE_PIXELS="${OPENCV_IO_MAX_IMAGE_PIXELS:-67108864}" \
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  "./tests/fuzz/fuzz_$target" "$corpus" -max_total_time="$seconds" -max_len=65536 \
  -print_final_stats=1 2>&1 | tee "$build/fuzz_$target.log" | grep -E "^#[0-9]+.*(DONE|pulse)|stat::number_of_executed_units|ERROR|SUMMARY" | tail -4
