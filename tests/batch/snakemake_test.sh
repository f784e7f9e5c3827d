#!/usr/bin/env bash
# The Snakemake workflow (workflow/Snakefile) on the local machine against a local
# `topocover batch` of the same manifest (8 simulator runs, a floor calibration and an
# evaluation that waits for it): the merged tables are equal but for the runs' times;
# started again, the workflow has nothing to do.
#   tests/batch/snakemake_test.sh TOPOCOVER DATASETS_DIR WORKFLOW_DIR
set -euo pipefail
bin="$1" datasets="$2" workflow="$3"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
command -v snakemake >/dev/null || { echo "snakemake is not installed (scripts/setup.sh installs it)"; exit 1; }
# A rendered trial to evaluate, with a floor calibration the workflow makes first.
"$bin" calibrate floor --points "$datasets/overhead-arena/calibrationPoints.xml" \
  --out "$work/render-floor.yml" >/dev/null
"$bin" render --truth "$datasets/trials/box_cylinder/truth.csv" --floor "$work/render-floor.yml" \
  --background "$datasets/overhead-arena/background.png" \
  --arena "$datasets/arenas/khepera_box_cylinder.env" --fps 5 --out "$work/trial.avi" >/dev/null
cat > "$work/manifest.yml" <<YAML
matrix:
  kind: sim
  env: [$datasets/environments/corridor_3.env, $datasets/environments/wide_room_mm.env]
  planner: [topological, boustrophedon-oracle]
  seed: [1, 2]
runs:
  - kind: evaluate
    video: trial.avi
    floor: calibrate:overhead
    arena: $datasets/arenas/khepera_box_cylinder.env
    resamples: 10
  - kind: calibrate
    name: overhead
    points: $datasets/overhead-arena/calibrationPoints.xml
YAML
"$bin" batch "$work/manifest.yml" --out "$work/local" --jobs 2 2>/dev/null
"$bin" batch merge "$work/local" --out "$work/local/table.csv" >/dev/null
snakemake -s "$workflow/Snakefile" --directory "$work" --cores 2 --quiet \
  --config manifest="$work/manifest.yml" out="$work/workflow" topocover="$bin" >"$work/log1" 2>&1 ||
  { cat "$work/log1"; exit 1; }
python3 "$(dirname "$0")/same_tables.py" "$work/local/table.json" \
  "$work/workflow/table.json" "made by the workflow" 10
snakemake -s "$workflow/Snakefile" --directory "$work" --cores 2 -n \
  --config manifest="$work/manifest.yml" out="$work/workflow" topocover="$bin" >"$work/log2" 2>&1
grep -q "Nothing to be done" "$work/log2" || { cat "$work/log2"; echo "started again, it would redo work"; exit 1; }
echo "started again: nothing to be done"
