#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz, clang, ASan + UBSan) into build-fuzz/ and runs each
# for SECONDS (default 300) on a working corpus seeded from tests/fuzz/corpus/<name>.
#   scripts/fuzz.sh [SECONDS] [NAME...]     NAME: ply obj stl vtk vtp markups session script args (default all but vtp)
# A crash stops that harness and leaves its input in build-fuzz/artifacts/<name>/crash-*; it
# reproduces with one command:   build-fuzz/bin/fuzz_<name> build-fuzz/artifacts/<name>/crash-...
# Exits non-zero when any harness found something. CI (scripts/test.sh) runs it with 15 s each.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-300}"
shift || true
names=("$@")
[ ${#names[@]} -eq 0 ] && names=(ply obj stl vtk markups session script args)
build="${PLANNER_FUZZ_BUILD_DIR:-$here/build-fuzz}"

if ! command -v clang++ >/dev/null 2>&1; then
  echo "fuzz.sh: clang++ is missing (scripts/install-deps.sh installs it)" >&2
  exit 2
fi
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$here}"
if [ ! -f "$build/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPLANNER_FUZZ=ON >/dev/null
fi
targets=()
for n in "${names[@]}"; do targets+=("fuzz_$n"); done
cmake --build "$build" -j "${PLANNER_JOBS:-2}" --target "${targets[@]}"

dict_for() {
  case "$1" in
    ply) echo "$here/tests/fuzz/ply.dict" ;; obj) echo "$here/tests/fuzz/obj.dict" ;;
    stl) echo "$here/tests/fuzz/stl.dict" ;; markups|script) echo "$here/tests/fuzz/json.dict" ;;
    args) echo "$here/tests/fuzz/args.dict" ;;
    *) echo "" ;;
  esac
}

# One harness: runs it, then writes its one-line summary to $build/fuzz-NAME.summary.
fuzz_one() {
  local n="$1"
  local corpus="$build/corpus/$n" artifacts="$build/artifacts/$n"
  mkdir -p "$corpus" "$artifacts"
  local dict
  dict="$(dict_for "$n")"
  # assimp (STL) leaks on malformed input; with leak detection on, every such input costs a
  # whole-heap leak scan (78 executions/s instead of thousands). Our code on the STL path is
  # the PLY/OBJ harnesses' too, which keep leak detection.
  # Those leaks also grow its memory (1.35 GB after 1e6 inputs): a higher RSS limit there, the
  # same 2 GB limit on any single allocation.
  local leaks=1 rss=2048
  [ "$n" = stl ] && leaks=0 rss=4096
  local log="$build/fuzz-$n.log"
  # -malloc_limit_mb: a reader that allocates 2 GB at once on a small input is a finding too.
  if UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" ASAN_OPTIONS="detect_leaks=1" \
    LSAN_OPTIONS="suppressions=$here/tests/fuzz/lsan.supp" \
    "$build/bin/fuzz_$n" "$corpus" "$here/tests/fuzz/corpus/$n" -max_total_time="$seconds" \
      -max_len=65536 -rss_limit_mb=$rss -malloc_limit_mb=2048 -timeout=10 -print_final_stats=1 -detect_leaks=$leaks \
      -artifact_prefix="$artifacts/" ${dict:+-dict="$dict"} >"$log" 2>&1; then
    local runs
    runs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')"
    echo "fuzz_$n: $runs executions, no finding" >"$build/fuzz-$n.summary"
  else
    echo "fuzz_$n: FOUND SOMETHING, see $log and $artifacts/" >"$build/fuzz-$n.summary"
    return 1
  fi
}

# Each harness is one process on one core: PLANNER_FUZZ_JOBS of them at a time (default 2,
# this machine's cores), so CI's 8 x 15 s take a minute, not two.
parallel="${PLANNER_FUZZ_JOBS:-2}"
failed=0
running=0
for n in "${names[@]}"; do
  echo "== fuzz_$n for ${seconds} s"
  rm -f "$build/fuzz-$n.summary"
  fuzz_one "$n" &
  running=$((running + 1))
  if [ "$running" -ge "$parallel" ]; then
    wait -n || failed=1
    running=$((running - 1))
  fi
done
while [ "$running" -gt 0 ]; do
  wait -n || failed=1
  running=$((running - 1))
done
for n in "${names[@]}"; do
  if grep -q "FOUND" "$build/fuzz-$n.summary" 2>/dev/null; then tail -n 40 "$build/fuzz-$n.log"; fi
  cat "$build/fuzz-$n.summary" 2>/dev/null || { echo "fuzz_$n: did not finish"; failed=1; }
done
exit $failed
