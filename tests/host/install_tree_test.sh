#!/usr/bin/env bash
# `cmake --install` gives a tree that works on its own: the executables find their modules and
# panels (bin/modules/), their libraries (lib/, through RPATH) and the default model
# (share/surgery-planner/models/), and no test fixture module is installed.
set -euo pipefail
build="$1"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
export PLANNER_PROBE_CACHE=off
unset PLANNER_MODULE_PATH
out="$("$work/prefix/bin/planner-cli" modules)"
echo "$out"
grep -q $'^fat-grafting\t' <<<"$out"
grep -q $'^physics-scenarios\t' <<<"$out"
if grep -qE $'^(echo|view-demo)\t' <<<"$out"; then echo "a test fixture module was installed" >&2; exit 1; fi
test -f "$work/prefix/bin/modules/fat-grafting/web/index.html"
models="$work/prefix/share/surgery-planner/models"
"$work/prefix/bin/planner-cli" run fat-grafting --model "$models/phantom-head.ply" --units mm \
  --markers "$models/phantom-left-cheek.mrk.json" --volume-cm3 5 --out "$work/out" >"$work/stdout.json"
grep -q '"status": "converged"' "$work/out/report.json"
echo "installed tree: modules listed, the phantom job converged"
