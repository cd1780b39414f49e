#!/bin/sh
# Panel tests in headless Chromium: tests/host/panel/run.sh BUILD_DIR
# (needs Debian's chromium and node; installs playwright-core here on first run).
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-${PLANNER_BUILD_DIR:-$here/../../../../build}}
command -v node >/dev/null || { echo "SKIP: node is not installed"; exit 0; }
[ -x "${PLANNER_CHROMIUM:-/usr/bin/chromium}" ] || { echo "SKIP: chromium is not installed (apt-get install chromium)"; exit 0; }
if [ ! -d "$here/node_modules/playwright-core" ]; then
  (cd "$here" && npm install --no-audit --no-fund --silent)
fi
exec node "$here/run-panel-tests.js" "$build"
