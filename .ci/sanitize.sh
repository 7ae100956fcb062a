#!/usr/bin/env bash
# Builds the C++ core and its GoogleTest suite with AddressSanitizer + UBSan
# (top-level option LASTRESORT_SANITIZE) in build/sanitize and runs ctest.
# Any sanitizer report aborts the test that triggered it (halt_on_error), so
# the run fails. Usage: .ci/sanitize.sh [extra ctest arguments]

set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${LASTRESORT_JOBS:-2}"

cmake -S . -B build/sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLASTRESORT_BUILD_PYTHON=OFF -DLASTRESORT_SANITIZE=ON >/dev/null
cmake --build build/sanitize -j "$jobs"

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
cd build/sanitize
ctest --output-on-failure -j "$jobs" "$@"
echo "sanitize: no sanitizer report"
