#!/usr/bin/env bash
# install_tree_test.sh BUILD PYTHON REFERENCE_DIR: `cmake --install` gives a tree that works on its
# own and anywhere: installed into a temporary prefix and then moved (so nothing can lean on the
# absolute install path), its executables find their modules and panels (bin/modules/), their
# libraries (lib/, through RUNPATH $ORIGIN/../lib) and the phantom (share/surgery-planner/models/),
# also when called through a link as /usr/bin/planner-cli is in the package; no test fixture
# module is installed; the phantom job gives the build tree's report (REFERENCE_DIR/report.json).
set -euo pipefail
build="$1"; python="$2"; reference="$3"; here="$(cd "$(dirname "$0")" && pwd)"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
mv "$work/prefix" "$work/moved"
prefix="$work/moved"
export PLANNER_PROBE_CACHE=off
unset PLANNER_MODULE_PATH LD_LIBRARY_PATH
ln -s "$prefix/bin/planner-cli" "$work/planner-cli-link"
out="$("$work/planner-cli-link" modules)"
echo "$out"
for id in fat-grafting compare physics-scenarios; do
  grep -q "^$id"$'\t'".*$prefix/bin/modules/" <<<"$out" || { echo "module $id not found in the installed tree" >&2; exit 1; }
done
if grep -qE $'^(echo|view-demo|hello)\t' <<<"$out" || find "$prefix" -name 'libfixture-*' | grep -q .; then
  echo "a test fixture module was installed" >&2; exit 1
fi
for f in bin/modules/fat-grafting/web/index.html bin/modules/compare/web/index.html bin/planner-module-probe \
         bin/slicer-modules/fat-grafting share/surgery-planner/models/README.md share/doc/surgery-planner/copyright; do
  test -e "$prefix/$f" || { echo "not installed: $f" >&2; exit 1; }
done
# The 3D Slicer wrapper, moved with the tree, still finds its planner-cli.
"$prefix/bin/slicer-modules/fat-grafting" --xml | grep -q '<executable>'
if [ -e "$build/bin/planner" ]; then
  test -x "$prefix/bin/planner" || { echo "the desktop was built but not installed" >&2; exit 1; }
  "$prefix/bin/planner" --help >/dev/null   # its libraries resolve from the moved tree (no window)
fi
if find "$prefix" -iname '*lee-perry*' | grep -q .; then echo "the shared head scan was installed" >&2; exit 1; fi
"$here/run_phantom.sh" "$prefix/bin/planner-cli" "$prefix/share/surgery-planner/models" "$work/out"
"$python" "$here/compare_reports.py" "$reference/report.json" "$work/out/report.json"
echo "installed and moved tree: modules listed, the phantom job gives the build tree's report"
