#!/usr/bin/env bash
# deb_package_test.sh BUILD PYTHON REFERENCE_DIR VERSION: the Debian package CPack makes from the built
# tree (no compiling: cpack only installs and packs, into a temporary folder) has its name,
# version and maintainer, holds no SDK, no test fixture and not the shared head scan,
# and, unpacked with dpkg-deb -x (what dpkg does, without touching this machine's /opt), runs the
# phantom job to the build tree's report (REFERENCE_DIR/report.json). Installing it for real on a
# fresh Debian 12: README, "Package".
# Depends is left out here: dpkg-shlibdeps takes ~10 of the ~11 s cpack needs (measured on the
# headless build, 2 busy cores), so scripts/package.sh, which computes it, checks it instead.
set -euo pipefail
build="$1"; python="$2"; reference="$3"; version="$4"; here="$(cd "$(dirname "$0")" && pwd)"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/pkg" -D CPACK_DEBIAN_PACKAGE_SHLIBDEPS=OFF >"$work/cpack.log" || { cat "$work/cpack.log"; exit 1; }
deb="$(ls "$work"/pkg/surgery-planner_*.deb)"
echo "package: $(basename "$deb")"
dpkg-deb -f "$deb" Package Version Maintainer
test "$(dpkg-deb -f "$deb" Package)" = surgery-planner
test "$(dpkg-deb -f "$deb" Version)" = "$version"
dpkg-deb -f "$deb" Maintainer | grep -q '@'
dpkg-deb -c "$deb" >"$work/contents"
if grep -qiE 'lee-perry|/include/|\.cmake$|libfixture-|libview-demo|libhello' "$work/contents"; then
  echo "the package holds what it must not (head scan, SDK, test fixtures):" >&2
  grep -iE 'lee-perry|/include/|\.cmake$|libfixture-|libview-demo|libhello' "$work/contents" >&2; exit 1
fi
dpkg-deb -x "$deb" "$work/root"
test "$(readlink "$work/root/usr/bin/planner-cli")" = /opt/surgery-planner/bin/planner-cli
# Debian's copyright file, where Debian looks for it (cmake/debian/copyright).
grep -q '^Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/' \
  "$work/root/usr/share/doc/surgery-planner/copyright"
opt="$work/root/opt/surgery-planner"
unset LD_LIBRARY_PATH
if [ -e "$build/bin/planner" ]; then
  test "$(readlink "$work/root/usr/bin/planner")" = /opt/surgery-planner/bin/planner
  "$opt/bin/planner" --help >/dev/null   # the desktop's libraries resolve (no window)
fi
"$here/run_phantom.sh" "$opt/bin/planner-cli" "$opt/share/surgery-planner/models" "$work/out"
"$python" "$here/compare_reports.py" "$reference/report.json" "$work/out/report.json"
echo "the unpacked package runs the phantom job to the build tree's report"
