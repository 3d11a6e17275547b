#!/usr/bin/env bash
# Builds texplore with warnings as errors and runs the whole test suite, then
# the sanitizer builds: ASan+UBSan over everything, TSan over the concurrent
# parts (RTMBA, parallel rollouts, real-time envs, concurrent queries), then
# a bounded fuzzing run (60 s per libFuzzer target, built with clang).
# Usage: tools/test.sh [--no-sanitizers]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
sanitizers=1
[[ "${1:-}" == "--no-sanitizers" ]] && sanitizers=0

step() { echo; echo "=== $* ($(date +%T))"; }

step "build (Release, -Werror)"
cmake -S . -B build-ci -G Ninja -DCMAKE_BUILD_TYPE=Release -DTEXPLORE_WERROR=ON -DTEXPLORE_WITH_ROS=ON >/dev/null
cmake --build build-ci -j"$jobs"
step "tests"
ctest --test-dir build-ci --output-on-failure -j"$jobs" --timeout 600

# The sanitizer passes build every plugin (tests load them all) but only the
# test programs that exercise the host, the ABI boundary and the concurrent
# parts, so the whole script stays well inside CI's time on 2 cores.
asan_tests=(test_core test_loader test_reliability test_boundary test_abi_layout test_abi10_compat test_conformance_reference
            test_conformance_all_plugins test_conformance_checks test_conform_cli
            test_texplore_model test_uct_planner test_random_forest test_m5_tree test_c45_tree test_two_rooms
            test_mountain_car)
tsan_tests=(test_core test_boundary test_conformance_reference test_texplore_model test_uct_planner
            test_random_forest test_vehicle_velocity test_experiments)
if [[ $sanitizers == 1 ]]; then
  step "build (ASan+UBSan)"
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DTEXPLORE_WERROR=ON \
    -DTEXPLORE_SANITIZE=address,undefined -DTEXPLORE_BUILD_BENCH=OFF >/dev/null
  cmake --build build-asan -j"$jobs" --target texplore "${asan_tests[@]}"
  step "tests under ASan+UBSan"
  # intercept_tls_get_addr=0: GCC 12's runtime mistakes some dynamic TLS
  # blocks of dlopen'ed plugins for pre-2.25 glibc headers and LeakSanitizer's
  # tracer then segfaults at exit ("Tracer caught signal 11") after a test
  # passed; seen in CI on test_abi10_compat under load, fixed upstream in GCC 14.
  ASAN_OPTIONS=detect_leaks=1:intercept_tls_get_addr=0 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 900 \
      -L "^($(IFS='|'; echo "${asan_tests[*]}"))\$"

  step "build (TSan)"
  cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTEXPLORE_WERROR=ON \
    -DTEXPLORE_SANITIZE=thread -DTEXPLORE_BUILD_BENCH=OFF >/dev/null
  cmake --build build-tsan -j"$jobs" --target texplore "${tsan_tests[@]}"
  step "concurrent tests under TSan"
  TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$PWD/tools/tsan.supp" \
    ctest --test-dir build-tsan --output-on-failure -j"$jobs" --timeout 900 \
      -L "^($(IFS='|'; echo "${tsan_tests[*]}"))\$" -R 'Rtmba|RealTime|Realtime|Concurren|Parallel|Thread'

  # The fuzz targets in a clang build of their own: only the two host
  # libraries they link and the targets, then 60 s each (about 2.5 min in
  # all on 2 cores; fuzz/run.sh runs them longer).
  step "fuzz (libFuzzer, ASan+UBSan, 60 s per target)"
  fuzz/run.sh build-fuzz -max_total_time=60
fi
step "done"
