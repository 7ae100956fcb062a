#!/usr/bin/env bash
# Builds the C++ core and its tests with ThreadSanitizer in build/tsan and runs
# the tests whose work runs on several threads: recovery and improvement
# (planning reads the mesh while nothing writes it), the validator's face loop
# and its lock-free union-find, and recover_delaunay (the surface checked beside
# the Delaunay). TSan checks that; any report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${LASTRESORT_JOBS:-2}"
cmake -S . -B build/tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLASTRESORT_BUILD_PYTHON=OFF -DLASTRESORT_TSAN=ON >/dev/null
cmake --build build/tsan -j "$jobs" --target lastresort_core_tests
export TSAN_OPTIONS="halt_on_error=1"
build/tsan/tests/core/lastresort_core_tests \
  --gtest_filter='Determinism*:BoundaryRecovery*:BadInputRecovery*:Improve*:ConcurrentUnionFind*:Validate*:RecoverDelaunay*'
echo "tsan: no data race reported"
