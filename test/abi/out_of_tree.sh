#!/usr/bin/env bash
# Out-of-tree check of the SDK: install the current build tree into a fresh
# prefix, build sdk/examples (an environment, chain_walk, and a learner,
# knn_learner) against it with find_package(TexploreSDK), check that the
# package points into the prefix and brings no yaml-cpp, TBB or MPI, load the
# resulting plugins with the installed host (`texplore plugins`, `texplore
# describe`, `texplore run` of each example's YAML, shortened) and run the
# examples' own tests.
set -euo pipefail

build_tree="" example="" work="" cmake="cmake" ctest="ctest" generator="Ninja" cxx="" flags=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-tree) build_tree="$2"; shift 2 ;;
    --example) example="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --cmake) cmake="$2"; shift 2 ;;
    --ctest) ctest="$2"; shift 2 ;;
    --generator) generator="$2"; shift 2 ;;
    --cxx) cxx="$2"; shift 2 ;;
    --flags) flags="$2"; shift 2 ;;
    *) echo "out_of_tree.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[[ -n "$build_tree" && -n "$example" && -n "$work" ]] || {
  echo "usage: out_of_tree.sh --build-tree DIR --example DIR --work DIR [...]" >&2; exit 2; }

fail() { echo "FAIL: $*" >&2; exit 1; }
step() { echo "== $*"; }

rm -rf "$work"
mkdir -p "$work"
prefix="$work/prefix"
unset TEXPLORE_PLUGIN_PATH

step "install $build_tree into $prefix"
"$cmake" --install "$build_tree" --prefix "$prefix" > "$work/install.log" 2>&1 ||
  { cat "$work/install.log" >&2; fail "cmake --install failed (is the build tree fully built?)"; }
[[ -x "$prefix/bin/texplore" ]] || fail "no bin/texplore in the installed prefix"
[[ -f "$prefix/include/texplore/abi.h" ]] || fail "abi.h not installed"
[[ -f "$prefix/include/texplore/conformance.hpp" ]] || fail "conformance.hpp not installed"
compgen -G "$prefix/lib*/libtexplore_host.so" > /dev/null || fail "libtexplore_host.so not installed"

step "configure $example against the installed SDK"
configure=("$cmake" -S "$example" -B "$work/build" -G "$generator"
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release)
[[ -n "$cxx" ]] && configure+=(-DCMAKE_CXX_COMPILER="$cxx")
if [[ -n "$flags" ]]; then
  configure+=(-DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags"
    -DCMAKE_MODULE_LINKER_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="$flags")
fi
"${configure[@]}" > "$work/configure.log" 2>&1 ||
  { cat "$work/configure.log" >&2; fail "configuring the example failed"; }

step "TEXPLORE_EXECUTABLE and TEXPLORE_PLUGIN_DIR point into the prefix"
# The examples print both ("-- examples: NAME=value") when they configure.
package_path() {
  sed -n "s/^-- examples: $1=//p" "$work/configure.log" | tail -n 1
}
same_path() { [[ -n "$1" && "$(realpath -m "$1")" == "$(realpath -m "$2")" ]]; }
executable=$(package_path TEXPLORE_EXECUTABLE)
plugin_dir_var=$(package_path TEXPLORE_PLUGIN_DIR)
same_path "$executable" "$prefix/bin/texplore" ||
  fail "TEXPLORE_EXECUTABLE is '$executable', not $prefix/bin/texplore"
same_path "$plugin_dir_var" "$prefix/lib/texplore/plugins" ||
  fail "TEXPLORE_PLUGIN_DIR is '$plugin_dir_var', not $prefix/lib/texplore/plugins"
echo "$executable"
echo "$plugin_dir_var"

step "build the examples"
"$cmake" --build "$work/build" -j2 > "$work/build.log" 2>&1 ||
  { cat "$work/build.log" >&2; fail "building the examples failed"; }

step "the package brings no yaml-cpp, TBB or MPI"
# Neither found (CMakeCache.txt) nor on any compile or link line (build.ninja,
# or link.txt and flags.make for the Makefile generators).
found=$(grep -Ei '^(yaml-cpp|tbb|mpi)[^:=]*:' "$work/build/CMakeCache.txt" || true)
[[ -z "$found" ]] || fail "configuring against the SDK found: $(echo $found)"
build_files=()
while IFS= read -r f; do build_files+=("$f"); done < <(find "$work/build" -name build.ninja -o -name link.txt -o -name flags.make)
[[ ${#build_files[@]} -gt 0 ]] || fail "no build.ninja or link.txt in $work/build"
leaked=$(grep -hEio 'yaml-cpp|tbb|libmpi|openmpi' "${build_files[@]}" | sort -u || true)
[[ -z "$leaked" ]] || fail "the example's build uses $(echo $leaked) (see ${build_files[*]})"

plugin_dir="$work/build/plugins"
# name kind: the plugins the examples build.
plugins=("chain_walk env" "knn_learner learner")

step "texplore plugins --plugin-path $plugin_dir"
listing=$("$prefix/bin/texplore" plugins --plugin-path "$plugin_dir" 2>&1) ||
  { echo "$listing" >&2; fail "texplore plugins failed"; }
echo "$listing"

for entry in "${plugins[@]}"; do
  read -r name kind <<< "$entry"
  plugin="$plugin_dir/tx_$name.so"
  [[ -f "$plugin" ]] || fail "the examples did not produce $plugin"

  step "tx_$name.so exports only the entry symbol"
  if command -v nm > /dev/null; then
    exported=$(nm -D --defined-only "$plugin" | awk '$2 ~ /^[TDBRVW]$/ {print $3}' | sort -u)
    [[ "$exported" == "texplore_plugin_entry" ]] ||
      fail "tx_$name.so exports more than texplore_plugin_entry: $(echo $exported)"
  fi

  line=$(grep -E "(^|[[:space:]])$name([[:space:]]|\$)" <<< "$listing" || true)
  [[ -n "$line" ]] || fail "texplore plugins does not list $name"
  grep -q "$kind" <<< "$line" || fail "$name is not listed as a $kind: $line"
  grep -q '1\.0\.0' <<< "$line" || fail "$name's version 1.0.0 is not listed: $line"
  grep -q "tx_$name\.so" <<< "$line" || fail "$name's file is not listed: $line"
done

# describe_mentions NAME WORD...: `texplore describe NAME` names every WORD.
describe_mentions() {
  local name="$1"; shift
  step "texplore describe $name"
  description=$(TEXPLORE_PLUGIN_PATH="$plugin_dir" "$prefix/bin/texplore" describe "$name" 2>&1) ||
    { echo "$description" >&2; fail "texplore describe $name failed"; }
  echo "$description"
  for word in "$@"; do
    grep -q "$word" <<< "$description" || fail "texplore describe $name does not mention '$word'"
  done
}
describe_mentions chain_walk length slip goal_reward return_reward max_steps Strens
describe_mentions knn_learner "k (int" max_examples eviction integer_inputs feature_drop reservoir

# `texplore conform` on the built libraries, by path: the checks a plugin
# repository runs without GoogleTest or the core (exit 0: every check passed).
for lib in tx_chain_walk.so tx_knn_learner.so; do
  step "texplore conform $lib"
  "$prefix/bin/texplore" conform "$plugin_dir/$lib" > "$work/conform_${lib%.so}.log" 2>&1 ||
    { cat "$work/conform_${lib%.so}.log" >&2; fail "texplore conform $lib failed"; }
  tail -n 1 "$work/conform_${lib%.so}.log"
done

# run_shortened FILE TRIALS EPISODES: `texplore run` of an example's YAML with
# fewer trials and episodes, its output under $work/results/FILE.
run_shortened() {
  local file="$1" trials="$2" episodes="$3" out="$work/results/${1%.yaml}"
  step "texplore run $file (shortened to $trials trial(s) of $episodes episode(s))"
  # plugins.paths in the file is relative to it: build/plugins = $work/build/plugins.
  sed -e "s/^  trials: .*/  trials: $trials/" -e "s/^  episodes: .*/  episodes: $episodes/" \
    -e "s#^  output: .*#  output: $out#" "$example/$file" > "$work/$file"
  grep -q "^  output: $out\$" "$work/$file" || fail "$file has no 'experiment: output:' line to redirect"
  (cd "$work" && "$prefix/bin/texplore" run "$file") > "$work/run_${file%.yaml}.log" 2>&1 ||
    { cat "$work/run_${file%.yaml}.log" >&2; fail "texplore run $file failed"; }
  tail -n 2 "$work/run_${file%.yaml}.log"
  [[ -s "$out/episodes.csv" && -s "$out/summary.json" ]] ||
    fail "texplore run $file wrote no episodes.csv / summary.json"
}
run_shortened chain_walk.yaml 1 2
run_shortened knn_learner.yaml 1 2

step "the examples' conformance and behaviour tests"
"$ctest" --test-dir "$work/build" --output-on-failure -j2 > "$work/ctest.log" 2>&1 ||
  { cat "$work/ctest.log" >&2; fail "the examples' tests failed"; }
tail -n 3 "$work/ctest.log"

echo "out-of-tree example: OK"
