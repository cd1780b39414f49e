#!/usr/bin/env bash
# Builds planner-bench and runs it under a virtual X display (the plots are drawn with VTK),
# writing docs/benchmarks/*.csv, *.png and report.md and printing the tables.
#   scripts/run-benchmarks.sh [--quick] [--only SECTION] [--out DIR]
# Environment: BUILD_DIR (default ../build-bench beside the checkout).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${BUILD_DIR:-$here/../build-bench}"
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPLANNER_BUILD_GUI=OFF \
      -DPLANNER_BUILD_BENCHMARKS=ON > /dev/null
ninja -C "$build" -j2 planner-bench
args=("$@")
if [[ ! " ${args[*]:-} " == *" --out "* ]]; then args+=(--out "$here/docs/benchmarks"); fi
if command -v xvfb-run > /dev/null && [[ -z "${DISPLAY:-}" ]]; then
  exec xvfb-run -a -s "-screen 0 1280x800x24" "$build/bin/planner-bench" "${args[@]}"
else
  exec "$build/bin/planner-bench" "${args[@]}"
fi
