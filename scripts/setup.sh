#!/usr/bin/env bash
# Installs whatever Debian packages are missing, configures (once) and builds.
# Idempotent: when nothing changed it checks the package list and runs an
# incremental build, which takes a few seconds.
#
#   scripts/setup.sh            # Release build in build/
#   BUILD_DIR=build-asan CMAKE_ARGS=-DTOPOCOVER_SANITIZE=ON scripts/setup.sh
# WEB_TOOLS_DIR: where the npm packages go (default BUILD_DIR/web-tools).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"

missing=()
while read -r pkg; do
  [[ -z "$pkg" || "$pkg" == \#* ]] && continue
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$pkg")
done < "$root/scripts/debian-packages.txt"
if ! command -v npm >/dev/null 2>&1; then missing+=(npm); fi

if [[ ${#missing[@]} -gt 0 ]]; then
  echo "setup: installing ${#missing[@]} missing Debian packages: ${missing[*]}" >&2
  if [[ $(id -u) -ne 0 ]]; then
    echo "setup: need root to install packages (run as root or install them by hand)" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# From the npm registry, pinned, installed once per build folder: uPlot, the charts
# the HTML reports inline (embedded at build time, report/CMakeLists.txt), and
# playwright-core for the browser tests (no browser download: it drives Debian's
# chromium).
npm_packages=(uplot@1.6.32 playwright-core@1.66.0)
web_tools="${WEB_TOOLS_DIR:-$build_dir/web-tools}"
npm_missing=()
for spec in "${npm_packages[@]}"; do
  name="${spec%@*}" version="${spec##*@}"
  manifest="$web_tools/node_modules/$name/package.json"
  if [[ ! -f "$manifest" ]] || ! grep -q "\"version\": \"$version\"" "$manifest"; then
    npm_missing+=("$spec")
  fi
done
if [[ ${#npm_missing[@]} -gt 0 ]]; then
  echo "setup: installing from the npm registry into $web_tools: ${npm_missing[*]}" >&2
  mkdir -p "$web_tools"
  # Every package at once: an install of some alone would remove the others.
  npm install --prefix "$web_tools" --no-save --no-audit --no-fund --loglevel=error \
    "${npm_packages[@]}" >/dev/null
fi

if [[ ! -f "$build_dir/CMakeCache.txt" ]]; then
  cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release ${CMAKE_ARGS:-} >/dev/null
fi
jobs=$(nproc 2>/dev/null || echo 2)
cmake --build "$build_dir" -j "$jobs"
