#!/usr/bin/env bash
# Builds texplore with warnings as errors and runs the whole test suite, then
# the sanitizer builds: ASan+UBSan over everything, TSan over the concurrent
# parts (RTMBA, parallel rollouts, real-time envs, concurrent queries).
# Usage: tools/test.sh [--no-sanitizers]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
sanitizers=1
[[ "${1:-}" == "--no-sanitizers" ]] && sanitizers=0

step() { echo; echo "=== $* ($(date +%T))"; }

step "build (Release, -Werror)"
cmake -S . -B build-ci -G Ninja -DCMAKE_BUILD_TYPE=Release -DTEXPLORE_WERROR=ON >/dev/null
cmake --build build-ci -j"$jobs"
step "tests"
ctest --test-dir build-ci --output-on-failure -j"$jobs" --timeout 600

if [[ $sanitizers == 1 ]]; then
  step "build (ASan+UBSan)"
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DTEXPLORE_WERROR=ON \
    -DTEXPLORE_SANITIZE=address,undefined -DTEXPLORE_BUILD_BENCH=OFF >/dev/null
  cmake --build build-asan -j"$jobs"
  step "tests under ASan+UBSan"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 900 -LE slow

  step "build (TSan)"
  cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTEXPLORE_WERROR=ON \
    -DTEXPLORE_SANITIZE=thread -DTEXPLORE_BUILD_BENCH=OFF >/dev/null
  cmake --build build-tsan -j"$jobs"
  step "concurrent tests under TSan"
  TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" \
    ctest --test-dir build-tsan --output-on-failure -j"$jobs" --timeout 900 \
      -R 'Rtmba|RealTime|Realtime|Concurren|Parallel|Thread'
fi
step "done"
