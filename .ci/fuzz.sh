#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang, ASan + UBSan) in
# build/fuzz and runs each for a bounded time from its seed corpus.
# Usage: .ci/fuzz.sh [seconds per target, default 30] [target ...]
# Fails on any crash, sanitizer report, timeout or out-of-memory; the input
# that triggered it is left in build/fuzz/findings/<target>/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
shift || true
jobs="${LASTRESORT_JOBS:-2}"

if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ missing; install it with: apt-get install clang libclang-rt-14-dev" >&2
  exit 2
fi
cmake -S tests/fuzz -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ >/dev/null
cmake --build build/fuzz -j "$jobs"

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for t in fuzz_medit_io fuzz_delaunay fuzz_cavity fuzz_recovery; do
    if [ -x "build/fuzz/$t" ]; then targets+=("$t"); else echo "fuzz: $t not built (its core sources are missing), skipped"; fi
  done
fi

# fuzz_medit_io writes its inputs to files: keep them in memory when possible.
if [ -z "${TMPDIR:-}" ] && [ -w /dev/shm ]; then export TMPDIR=/dev/shm; fi
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
status=0
for t in "${targets[@]}"; do
  corpus="build/fuzz/corpus/$t"     # grows during runs; the seeds stay clean
  findings="build/fuzz/findings/$t"
  mkdir -p "$corpus" "$findings"
  dict=()
  [ -f "tests/fuzz/$t.dict" ] && dict=("-dict=tests/fuzz/$t.dict")
  echo "== $t: ${seconds}s"
  if "build/fuzz/$t" "$corpus" "tests/fuzz/corpus/$t" "${dict[@]}" -max_total_time="$seconds" \
       -rss_limit_mb=2048 -timeout=10 -max_len=4096 -print_final_stats=1 \
       -artifact_prefix="$findings/" >"build/fuzz/$t.log" 2>&1; then
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb|cov:" "build/fuzz/$t.log" | tail -3
  else
    status=1
    echo "fuzz: $t FAILED; log: build/fuzz/$t.log; inputs: $findings/" >&2
    grep -E "ERROR|FUZZ_CHECK|SUMMARY|runtime error|Test unit written" "build/fuzz/$t.log" | head -20 >&2
  fi
done
exit $status
