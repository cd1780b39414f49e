#!/usr/bin/env bash
# Every test, from a fresh machine: install, build, the CTest suite (GUI tests under Xvfb,
# panel tests in headless Chromium), then the module's tests under AddressSanitizer and
# ThreadSanitizer (skip those with PLANNER_SKIP_SANITIZERS=1), then the fuzz harnesses for 15 s
# each (skip with PLANNER_SKIP_FUZZ=1).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/install-deps.sh"
"$here/scripts/build.sh" -DPLANNER_REQUIRE_ALL_TESTS=ON
[ "$(id -u)" -eq 0 ] && export QTWEBENGINE_DISABLE_SANDBOX=1
export QT_QPA_PLATFORM="${QT_QPA_PLATFORM:-xcb}"

echo "== ctest"
log="$here/build/ctest-last.log"
xvfb-run -a -s "-screen 0 1280x800x24" \
  ctest --test-dir "$here/build" --output-on-failure -j 2 --timeout 900 | tee "$log"
# Skipped: only where the README calls a feature optional (the shared head scan); a missing tool
# fails the configure (PLANNER_REQUIRE_ALL_TESTS). The GUI and panel stages must have run.
echo "== ctest: $(grep -c '(Skipped)$' "$log") skipped, $(grep -c '(Disabled)$' "$log") disabled (listed above)"
for t in 'Panel\.HeadlessChromium' 'Screenshot\.' 'Window\.' 'Pick\.'; do
  grep -qE "Test +#[0-9]+: $t.* Passed" "$log" || { echo "== no $t test passed: the GUI or panel stage did not run" >&2; exit 1; }
done

if [ "${PLANNER_SKIP_SANITIZERS:-0}" != 1 ]; then
  # PLANNER_SANITIZERS="address,undefined thread" adds UBSan to the ASan build (the fuzz
  # harnesses below run under ASan and UBSan already).
  for s in ${PLANNER_SANITIZERS:-address thread}; do
    echo "== module and host tests under -fsanitize=$s"
    PLANNER_BUILD_DIR="$here/build-${s//,/-}" PLANNER_BUILD_TYPE=RelWithDebInfo \
      PLANNER_TARGETS="fat_grafting_tests host_core_tests" \
      "$here/scripts/build.sh" -DPLANNER_SANITIZE=$s -DPLANNER_BUILD_GUI=OFF -DPLANNER_BUILD_BENCHMARKS=OFF
    # ThreadSanitizer leaves out the shared head's long single-job solves (OpenScan, HeadScan:
    # ~2 of its ~3.5 min, no thread there that the other tests do not run); AddressSanitizer runs all.
    filter="*"
    [ "$s" = thread ] && filter="-OpenScan.*:HeadScan.*"
    # The two test programs side by side, one a core: each is mostly one thread.
    pids=()
    for t in fat_grafting_tests host_core_tests; do
      TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" ASAN_OPTIONS="detect_leaks=1" \
        UBSAN_OPTIONS="halt_on_error=1 print_stacktrace=1" \
        "$here/build-${s//,/-}/bin/$t" --gtest_brief=1 --gtest_filter="$filter" \
        >"$here/build-${s//,/-}/$t.log" 2>&1 &
      pids+=($!)
    done
    status=0
    for i in 0 1; do wait "${pids[$i]}" || status=1; done
    for t in fat_grafting_tests host_core_tests; do
      echo "-- $t"
      cat "$here/build-${s//,/-}/$t.log"
    done
    [ "$status" -eq 0 ] || { echo "== $s: a test program failed (its output is above)"; exit 1; }
  done
fi
# Every fuzz harness but vtp for a short fixed time (8 x 15 s; building the harnesses takes a few
# minutes on a fresh machine, seconds with ccache). scripts/fuzz.sh SECONDS for a longer run.
if [ "${PLANNER_SKIP_FUZZ:-0}" != 1 ]; then
  echo "== fuzz harnesses, 15 s each"
  "$here/scripts/fuzz.sh" 15
fi
echo "== all tests passed${PLANNER_SKIP_SANITIZERS:+ (sanitizer stage skipped: PLANNER_SKIP_SANITIZERS)}${PLANNER_SKIP_FUZZ:+ (fuzz stage skipped: PLANNER_SKIP_FUZZ)}"
