#!/usr/bin/env bash
# Builds the libFuzzer targets in their own clang build directory (only them
# and the two host libraries they link: no plugin, no test) and runs each on
# its corpus, seeded from experiments/ and test/reliability/yaml/.
#
# Usage: fuzz/run.sh [BUILD_DIR] [libFuzzer options...]
#   fuzz/run.sh build-fuzz -max_total_time=60    each target for 60 s (tools/test.sh)
#   fuzz/run.sh build-fuzz -runs=1000000         10^6 inputs each (docs/reliability.md)
# Exits non-zero when a target finds a crash, a sanitizer error, a leak, an
# input slower than 10 s or one needing more than 2 GB; the input is saved
# in BUILD_DIR/fuzz/findings/. Corpora grow in BUILD_DIR/fuzz/corpus/.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build-fuzz}
shift || true
options=("$@")
[[ ${#options[@]} -eq 0 ]] && options=(-max_total_time=60)

CC=clang CXX=clang++ cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTEXPLORE_WERROR=ON \
  -DTEXPLORE_FUZZ=ON -DTEXPLORE_BUILD_TESTS=OFF -DTEXPLORE_BUILD_BENCH=OFF | grep -E "fuzz|Error" || true
grep -q "^build texplore_fuzz:" "$dir/build.ninja" ||
  { echo "fuzz/run.sh: the fuzz targets are not configured in $dir (see the message above)" >&2; exit 1; }
cmake --build "$dir" -j"$(nproc)" --target texplore_fuzz
mkdir -p "$dir/fuzz/findings"
for target in fuzz_experiment_yaml fuzz_params; do
  [[ -x "$dir/bin/$target" ]] || { echo "fuzz/run.sh: $dir/bin/$target was not built (is clang's libFuzzer installed?)" >&2; exit 1; }
  mkdir -p "$dir/fuzz/corpus/$target"
  log="$dir/fuzz/$target.log"
  echo "--- $target ${options[*]}"
  start=$(date +%s)
  status=0
  "$dir/bin/$target" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$dir/fuzz/findings/$target-" "${options[@]}" \
    "$dir/fuzz/corpus/$target" "$dir/fuzz/seeds" >"$log" 2>&1 || status=$?
  grep -aE "^(#[0-9]+ +DONE|Done [0-9]+ runs|stat::number_of_executed_units|stat::peak_rss_mb|==[0-9]+==|SUMMARY|fuzz_[a-z_]+: )" "$log" || true
  echo "--- $target: exit $status after $(( $(date +%s) - start )) s (log: $log)"
  [[ $status -eq 0 ]] || exit "$status"
done
