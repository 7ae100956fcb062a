#!/usr/bin/env bash
# Builds the C++ core and its GoogleTest suite with AddressSanitizer + UBSan
# (top-level option LASTRESORT_SANITIZE) in build/sanitize and runs ctest.
# Any sanitizer report aborts the test that triggered it (halt_on_error), so
# the run fails. Usage: .ci/sanitize.sh [extra ctest arguments]
#
# Wall-clock assertions mean nothing under ASan (3-10x slower): the tests that
# make them (LASTRESORT_TIMING_TESTS, a ctest regex) run in a second pass where
# only a sanitizer report fails the script, not a missed time limit.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${LASTRESORT_JOBS:-2}"
timing="${LASTRESORT_TIMING_TESTS:-Fast|Speed|SphereIsCleanAndDentedSphereIsNot}"

cmake -S . -B build/sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLASTRESORT_BUILD_PYTHON=OFF -DLASTRESORT_SANITIZE=ON >/dev/null
cmake --build build/sanitize -j "$jobs"

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
cd build/sanitize
ctest --output-on-failure -j "$jobs" -E "$timing" "$@"

echo "== timing tests (time limits not enforced under sanitizers)"
log=timing_tests.log
ctest --output-on-failure -j "$jobs" -R "$timing" "$@" >"$log" 2>&1 || true
grep -E "tests passed|Passed|Failed" "$log" | tail -8
if grep -qE "==[0-9]+==ERROR|runtime error:|SUMMARY: (Address|Undefined|Leak)Sanitizer" "$log"; then
  echo "sanitize: sanitizer report in a timing test, see build/sanitize/$log" >&2
  exit 1
fi
# Every failed assertion there must be a time limit ("Expected: (seconds) < ...").
failures=$(grep -cE ": Failure$" "$log" || true)
time_limits=$(grep -cE "Expected: \(seconds\) <" "$log" || true)
if [ "$failures" != "$time_limits" ]; then
  echo "sanitize: a timing test failed for another reason than time, see build/sanitize/$log" >&2
  exit 1
fi
[ "$time_limits" = 0 ] || echo "sanitize: $time_limits time limit(s) missed under sanitizers (not an error)"
echo "sanitize: no sanitizer report"
