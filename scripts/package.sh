#!/usr/bin/env bash
# Builds the Debian package surgery-planner_VERSION_ARCH.deb into build/package/ (or
# $PLANNER_BUILD_DIR/package): builds only what is installed (the executables, the modules, the
# two libraries; the desktop too unless the build was configured with -DPLANNER_BUILD_GUI=OFF),
# then cpack, whose dpkg-shlibdeps computes Depends. Extra arguments go to cmake's configure step
# (e.g. -DPLANNER_BUILD_GUI=OFF for a headless package). Install it with
#   sudo apt install ./build/package/surgery-planner_*.deb
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PLANNER_BUILD_DIR:-$here/build}"
targets="planner-cli planner-module-probe planner_common planner_io module_fat_grafting module_compare module_physics_scenarios"
# The desktop when this build has it (configure first, so that a fresh build dir knows).
if [ ! -f "$build/build.ninja" ] || [ $# -gt 0 ]; then
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${PLANNER_BUILD_TYPE:-Release}" "$@" >/dev/null
fi
grep -q '^PLANNER_BUILD_GUI:BOOL=ON' "$build/CMakeCache.txt" && targets="$targets planner"
PLANNER_BUILD_DIR="$build" PLANNER_TARGETS="$targets" "$here/scripts/build.sh"
(cd "$build" && cpack -G DEB >/dev/null)
deb="$(ls -t "$build"/package/surgery-planner_*.deb | head -n 1)"
# A package whose Depends came out empty would install anywhere and fail at its first start.
depends="$(dpkg-deb -f "$deb" Depends)"
grep -q 'libc6' <<<"$depends" || { echo "package.sh: $deb has no computed Depends" >&2; exit 1; }
dpkg-deb -f "$deb" Package Version Depends
echo "$deb"
