#!/usr/bin/env bash
# run_phantom.sh PLANNER_CLI MODELS_DIR OUT: the main job (5 cm³ into the phantom's left cheek) with
# the planner-cli and the phantom of one tree (build, installed, unpacked package), so that the
# install tests run the very same command in each tree. ~1.5 s.
set -euo pipefail
cli="$1"; models="$2"; out="$3"
export PLANNER_PROBE_CACHE=off
unset PLANNER_MODULE_PATH
"$cli" run fat-grafting --model "$models/phantom-head.ply" --units mm \
  --markers "$models/phantom-left-cheek.mrk.json" --volume-cm3 5 --out "$out" --force --progress none >/dev/null
test -s "$out/report.json"
