#!/usr/bin/env bash
# The main job, from a fresh machine: install, build, then simulate a 10 cm³ fat graft into
# the left cheek of the project's own phantom head, headless, and print the report.
# Result: out/phantom-left-cheek/{result.ply, report.json, region-*.ply, region.json}.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/install-deps.sh"
"$here/scripts/build.sh"
out="${1:-$here/out/phantom-left-cheek}"
# No rm: an earlier export in $out is replaced by the export itself, and a folder holding anything
# else is refused (the program never deletes a file it did not write).
"$here/build/bin/planner-cli" run fat-grafting \
  --model "$here/resources/models/phantom-head.ply" --units mm \
  --markers "$here/resources/models/phantom-left-cheek.mrk.json" \
  --volume-cm3 10 --out "$out"
echo "== result written to $out"
