#!/usr/bin/env bash
# Configures and builds into build/ (or $PLANNER_BUILD_DIR) with Ninja and ccache, two jobs.
# Extra arguments go to cmake's configure step (e.g. -DPLANNER_SANITIZE=address).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PLANNER_BUILD_DIR:-$here/build}"
jobs="${PLANNER_JOBS:-2}"
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
# Paths relative to the checkout, so that another clone (CI's, a worktree) hits the same cache.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$here}"
if [ ! -f "$build/build.ninja" ] || [ $# -gt 0 ]; then
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${PLANNER_BUILD_TYPE:-Release}" "$@" >/dev/null
fi
cmake --build "$build" -j "$jobs" ${PLANNER_TARGETS:+--target $PLANNER_TARGETS}
