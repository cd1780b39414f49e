#!/usr/bin/env bash
# scripts/new-module.sh run into a temporary folder, the new module built there against the SDK
# installed from BUILD (unity build, warnings as errors), its logic's tests run, and the module
# listed and answering through planner-cli: what docs/WRITING_A_MODULE.md's "In ten minutes" says.
set -euo pipefail
build="$1"; repo="$(cd "$(dirname "$0")/../../.." && pwd)"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/sdk" --component runtime >/dev/null
cmake --install "$build" --prefix "$work/sdk" --component sdk >/dev/null
"$repo/scripts/new-module.sh" scar-length "$work/scar-length"
launcher=(); command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
export CCACHE_BASEDIR="$work"  # the temporary folder's name changes every run; the cache still hits
cmake -S "$work/scar-length" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/sdk" -DCMAKE_UNITY_BUILD=ON \
  -DCMAKE_CXX_FLAGS=-Werror "${launcher[@]}" >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/scar_length_tests" --gtest_brief=1
export PLANNER_MODULE_PATH="$work/build/modules"
out="$("$build/bin/planner-cli" modules)"
echo "$out"
grep -q $'^scar-length\t0.1.0\tABI 1' <<<"$out"
test -f "$work/build/modules/scar-length/web/index.html"
"$build/bin/planner-cli" run scar-length --help | grep -q -- '--scale X'
"$build/bin/planner-cli" run scar-length --x 3 --scale 1.5 | tee "$work/out.txt"
grep -q '"y": 4.5' "$work/out.txt"
# A value out of the table's range is a usage error (2), refused before any work.
set +e; "$build/bin/planner-cli" run scar-length --x 3 --scale 500 2>/dev/null; rc=$?; set -e
[ "$rc" = 2 ] || { echo "--scale 500: exit $rc, not 2"; exit 1; }
# The panel, when the desktop is built and the panel tests' playwright-core is installed
# (Panel.HeadlessChromium installs it): a few seconds of headless Chromium.
panel="$repo/tests/host/panel"
if [ -x "$build/bin/planner" ] && command -v node >/dev/null && [ -d "$panel/node_modules/playwright-core" ]; then
  node "$panel/template-panel.js" "$build" "$work/build/modules"
else
  echo "SKIP the panel: needs the desktop (bin/planner), node and $panel/node_modules/playwright-core"
fi
