#!/usr/bin/env bash
# check-package-on-fresh-debian.sh [DEB]: installs the Debian package on a fresh Debian 12 (a
# debootstrap'ed bookworm, minbase, in a chroot) and checks there what a clinic would do first:
#   - apt-get install --no-install-recommends ./DEB: its Depends alone must bring everything;
#   - planner-cli --version, planner-cli modules (all three modules found, none refused);
#   - the README's main job (10 cm³ into the packaged phantom's left cheek) against the build
#     tree's own run on the same BLAS (tests/install/compare_reports.py: every field but input
#     paths, hashes and seconds; then every field that differs at all, and the output files that
#     are not byte-identical);
#   - the package's Recommends (OpenBLAS) installed, the same job against the build tree on this
#     machine's BLAS;
#   - as a user (not root): planner-cli modules (the probe cache in ~/.cache) and the main job;
#   - compare (--mirror on the result) and physics-scenarios run;
#   - with the desktop: `planner --help`, then under Xvfb (installed after the package, a test
#     tool) the phantom with the fat-grafting panel, the main job through the module's commands,
#     its numbers against planner-cli's, and a screenshot;
#   - the copyright file and the changelog; lintian on the .deb when this machine has it.
# DEB defaults to the newest build/package/surgery-planner_*.deb (scripts/package.sh makes it);
# the build tree compared against is the one the package came from ($PLANNER_BUILD_DIR, default
# build/). Needs root, debootstrap and the Debian mirror (apt); not for CI (minutes, network).
# The pristine bookworm is debootstrap'ed once (~4 min) and kept as a tarball in
# $PLANNER_FRESH_DEBIAN_CACHE (default /tmp/planner-fresh-debian); every run unpacks a new copy of
# it, so each install starts from a system that has never seen the package (the .debs apt
# downloads are kept in the cache folder too).
# Measured times are in README, "Package".
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PLANNER_BUILD_DIR:-$here/build}"
deb="${1:-$(ls -t "$build"/package/surgery-planner_*.deb 2>/dev/null | head -n 1)}"
cache="${PLANNER_FRESH_DEBIAN_CACHE:-/tmp/planner-fresh-debian}"
mirror="${PLANNER_DEBIAN_MIRROR:-http://deb.debian.org/debian}"
[ "$(id -u)" -eq 0 ] || { echo "check-package-on-fresh-debian.sh: needs root (debootstrap, chroot, mount)" >&2; exit 1; }
[ -n "$deb" ] && [ -f "$deb" ] || { echo "no package: run scripts/package.sh first, or pass DEB" >&2; exit 1; }
command -v debootstrap >/dev/null || { echo "needs debootstrap: apt-get install -y debootstrap" >&2; exit 1; }
[ -x "$build/bin/planner-cli" ] || { echo "no build tree at $build (PLANNER_BUILD_DIR)" >&2; exit 1; }
start=$(date +%s)
step() { echo "== [$(( $(date +%s) - start )) s] $*"; }

if command -v lintian >/dev/null; then
  # Debian's package checker, for information: files in /opt are this package's choice (a
  # local add-on, FHS), an error only for packages of the Debian archive.
  step "lintian $(basename "$deb") (without its dir-or-file-in-opt lines)"
  lintian "$deb" 2>/dev/null | grep -v 'dir-or-file-in-opt' | sed 's/^/  /' || true
fi

mkdir -p "$cache"
pristine="$cache/bookworm-minbase.tar"
if [ ! -f "$pristine" ]; then
  step "debootstrap bookworm (minbase) from $mirror, once"
  rm -rf "$cache/debootstrap"
  debootstrap --variant=minbase bookworm "$cache/debootstrap" "$mirror" >"$cache/debootstrap.log" 2>&1 ||
    { tail -n 20 "$cache/debootstrap.log" >&2; exit 1; }
  tar -C "$cache/debootstrap" -cf "$pristine.part" . && mv "$pristine.part" "$pristine"
  rm -rf "$cache/debootstrap"
fi

work="$(mktemp -d /tmp/fresh-debian.XXXXXX)"
root="$work/root"
cleanup() {
  for m in "$root/var/cache/apt/archives" "$root/dev/pts" "$root/dev" "$root/proc" "$root/sys"; do
    mountpoint -q "$m" 2>/dev/null && umount -l "$m"
  done
  rm -rf --one-file-system "$work"
}
trap cleanup EXIT
step "a fresh copy of bookworm in $root"
mkdir -p "$root" && tar -C "$root" -xf "$pristine"
mount -t proc proc "$root/proc"
mount -t sysfs sys "$root/sys"
mount --bind /dev "$root/dev"
mount --bind /dev/pts "$root/dev/pts"
# The downloaded .debs are kept between runs (the system stays fresh: nothing is installed yet).
mkdir -p "$cache/apt-archives/partial"
mount --bind "$cache/apt-archives" "$root/var/cache/apt/archives"
cp /etc/resolv.conf "$root/etc/resolv.conf"
cp "$deb" "$root/tmp/"
in_root() { chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 \
  DEBIAN_FRONTEND=noninteractive "$@"; }

before="$(in_root dpkg-query -W -f='${binary:Package}\n' | wc -l)"
step "apt-get install ./$(basename "$deb") (no recommends: Depends alone) on a system of $before packages"
in_root apt-get update -qq
in_root apt-get install -y -qq --no-install-recommends "/tmp/$(basename "$deb")" >"$work/apt.log" 2>&1 ||
  { tail -n 30 "$work/apt.log" >&2; exit 1; }
echo "installed: $(in_root dpkg-query -W -f='${Package} ${Version}, ${Installed-Size} KiB' surgery-planner);" \
  "$(( $(in_root dpkg-query -W -f='${binary:Package}\n' | wc -l) - before )) packages installed with it"

step "planner-cli --version, planner-cli modules"
in_root planner-cli --version
in_root env PLANNER_PROBE_CACHE=off planner-cli modules | tee "$work/modules.txt"
for id in fat-grafting compare physics-scenarios; do
  grep -qP "^$id\t" "$work/modules.txt" || { echo "module $id not found in the package" >&2; exit 1; }
done
if grep -qi "refused" "$work/modules.txt"; then echo "a module was refused" >&2; exit 1; fi

m=/opt/surgery-planner/share/surgery-planner/models
# run_job NAME [LD_LIBRARY_PATH]: the README's main job, in the package (chroot) and in the build tree
# (with the chroot's BLAS when LD_LIBRARY_PATH is given), into $root/tmp/NAME and $work/NAME-build.
run_job() {
  in_root env PLANNER_PROBE_CACHE=off planner-cli run fat-grafting --model $m/phantom-head.ply --units mm \
    --markers $m/phantom-left-cheek.mrk.json --volume-cm3 10 --out "/tmp/$1" --progress none >/dev/null
  LD_LIBRARY_PATH="${2:-}" PLANNER_PROBE_CACHE=off "$build/bin/planner-cli" run fat-grafting \
    --model "$here/resources/models/phantom-head.ply" --units mm \
    --markers "$here/resources/models/phantom-left-cheek.mrk.json" --volume-cm3 10 \
    --out "$work/$1-build" --progress none >/dev/null
  echo "package: $(json_field "$root/tmp/$1/report.json" seconds) s, build tree: $(json_field "$work/$1-build/report.json" seconds) s (report.json seconds)"
  python3 "$here/tests/install/compare_reports.py" "$work/$1-build/report.json" "$root/tmp/$1/report.json"
  python3 "$here/tests/install/list_report_differences.py" "$work/$1-build/report.json" "$root/tmp/$1/report.json"
  for f in result.ply region-before.ply region-after.ply markers.mrk.json; do
    if cmp -s "$work/$1-build/$f" "$root/tmp/$1/$f"; then echo "  $f: byte-identical"; else echo "  $f: differs"; fi
  done
}
json_field() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$1" "$2"; }
# The BLAS a system runs CHOLMOD on: the target of Debian's libblas.so.3 alternative.
blas_of() { readlink -f "$1/etc/alternatives/libblas.so.3-x86_64-linux-gnu" 2>/dev/null | sed "s|^$1||"; }

blas="$(blas_of "$root")"
step "the main job on the packaged phantom (README: 10 cm³, left cheek), Depends alone: BLAS ${blas:-none}"
# The build tree on the same BLAS, where this machine has it: the same bits are expected then.
same_blas=""
if [ -n "$blas" ] && [ -f "$blas" ] && [ "$blas" != "$(blas_of "")" ]; then
  lapack="$(readlink -f "$root/etc/alternatives/liblapack.so.3-x86_64-linux-gnu" | sed "s|^$root||")"
  same_blas="$(dirname "$blas"):$(dirname "$lapack")"
  echo "(the build tree runs on the same BLAS: LD_LIBRARY_PATH=$same_blas)"
fi
run_job depends-only "$same_blas"

recommends="$(dpkg-deb -f "$deb" Recommends)"
if [ -n "$recommends" ]; then
  # apt brings a package's Recommends on its first install only; here they come after (the first
  # alternative of each), so that the same system shows both.
  wanted="$(echo "$recommends" | tr ',' '\n' | sed 's/|.*//; s/(.*)//; s/ //g')"
  step "apt-get install of the package's Recommends ($(echo $wanted)), as apt does by default"
  in_root apt-get install -y -qq --no-install-recommends $wanted >"$work/apt-recommends.log" 2>&1 ||
    { tail -n 30 "$work/apt-recommends.log" >&2; exit 1; }
  in_root dpkg-query -W -f='  ${binary:Package} ${Version}\n' $wanted
  step "the main job again, BLAS $(blas_of "$root"); the build tree on this machine's BLAS $(blas_of "")"
  run_job with-recommends
fi

step "as a user, not root: planner-cli modules (the probe cache in ~/.cache) and the main job into ~"
in_root useradd --create-home surgeon
as_user() { chroot --userspec=surgeon:surgeon "$root" /usr/bin/env -i HOME=/home/surgeon \
  PATH=/usr/bin:/bin LANG=C.UTF-8 "$@"; }
as_user planner-cli modules | grep -c '^' | sed 's/^/  modules found: /'
in_root test -s /home/surgeon/.cache/planner/module-probes.json && echo "  probe verdicts cached in ~/.cache/planner/module-probes.json"
as_user planner-cli run fat-grafting --model $m/phantom-head.ply --units mm \
  --markers $m/phantom-left-cheek.mrk.json --volume-cm3 10 --out /home/surgeon/phantom-left-cheek --progress none >/dev/null
python3 "$here/tests/install/compare_reports.py" "$root/tmp/with-recommends/report.json" "$root/home/surgeon/phantom-left-cheek/report.json"

step "the other modules: compare (the result against its mirror image), physics-scenarios (a few steps)"
in_root env PLANNER_PROBE_CACHE=off planner-cli run compare --a /tmp/with-recommends/result.ply --units mm --mirror \
  --markers $m/phantom-left-cheek.mrk.json --out /tmp/compare --progress none >/dev/null
echo "  compare: $(json_field "$root/tmp/compare/report.json" volume_between_cm3) cm³ between the cheek and its mirror; map.png $(stat -c %s "$root/tmp/compare/map.png") bytes"
in_root env PLANNER_PROBE_CACHE=off planner-cli run physics-scenarios --scenario falling-ball --steps 20 --progress none >"$work/scenario.json"
echo "  physics-scenarios: falling-ball, $(json_field "$work/scenario.json" steps) steps, finite: $(json_field "$work/scenario.json" finite)"

if in_root test -x /opt/surgery-planner/bin/planner; then
  step "the desktop: planner --help (its libraries resolve)"
  in_root planner --help >/dev/null
  step "the desktop headless (xvfb: a test tool, installed after the package): the phantom, the fat-grafting panel, the main job run through the module's commands, a screenshot"
  in_root apt-get install -y -qq --no-install-recommends xvfb xauth >"$work/apt-xvfb.log" 2>&1 ||
    { tail -n 30 "$work/apt-xvfb.log" >&2; exit 1; }
  cat >"$root/tmp/desktop-job.json" <<EOF
{"module": "fat-grafting", "steps": [
  {"call": "select_model", "args": {"model_id": "m1"}},
  {"call": "markers.load", "args": {"path": "$m/phantom-left-cheek.mrk.json"}},
  {"call": "region.confirm", "args": {}},
  {"wait_for": "region.ready", "timeout_s": 120, "fail_on": ["error"]},
  {"call": "params.set", "args": {"volume_cm3": 10}},
  {"call": "simulate.start", "args": {}},
  {"wait_for": "completed", "timeout_s": 300, "fail_on": ["error"]},
  {"call": "state", "args": {}, "print": true}]}
EOF
  in_root env QTWEBENGINE_DISABLE_SANDBOX=1 PLANNER_PROBE_CACHE=off xvfb-run -a -s "-screen 0 1280x900x24" \
    planner --model $m/phantom-head.ply --units mm --module fat-grafting --script /tmp/desktop-job.json \
    --screenshot /tmp/desktop.png \
    >"$work/desktop.json" 2>"$work/desktop.log" || { cat "$work/desktop.log" >&2; exit 1; }
  sed 's/^/  (planner) /' "$work/desktop.log" | head -n 20
  # The module's state after the run (the script's one printed value) against the CLI's report.
  python3 - "$work/desktop.json" "$root/tmp/with-recommends/report.json" <<'EOF'
import json, math, sys
state = json.loads(open(sys.argv[1]).readline())
cli = json.load(open(sys.argv[2]))
result = state["result"]
keys = ["status", "area_cm2", "injected_cm3", "volume_before_cm3", "volume_after_cm3", "iterations",
        "max_displacement_mm", "pressure_pa"]
diff = [k for k in keys if not (result[k] == cli[k] or (isinstance(cli[k], float) and math.isclose(result[k], cli[k], rel_tol=1e-9)))]
print(f"  desktop: {result['status']}, injected {result['injected_cm3']:.4f} cm³, volume "
      f"{result['volume_before_cm3']:.4f} -> {result['volume_after_cm3']:.4f} cm³; as planner-cli's report: "
      + ("yes" if not diff else f"NO, differs in {diff}"))
sys.exit(1 if diff else 0)
EOF
  in_root test -s /tmp/desktop.png
  cp "$root/tmp/desktop.png" "${PLANNER_FRESH_SCREENSHOT:-$cache/desktop.png}"
  echo "screenshot: ${PLANNER_FRESH_SCREENSHOT:-$cache/desktop.png}"
fi
step "the copyright file and the changelog"
for f in /usr/share/doc/surgery-planner/copyright /usr/share/doc/surgery-planner/changelog.gz; do
  in_root test -s "$f" || { echo "no $f in the package" >&2; exit 1; }
done
step "the package installs and runs on a fresh Debian 12 as the build tree does"
