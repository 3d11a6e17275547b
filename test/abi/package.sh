#!/usr/bin/env bash
# Drop-in packages, end to end: install the current build tree into a fresh
# prefix (the host and the SDK), build the SDK's package template
# (sdk/examples/package) out of tree with find_package(TexploreSDK), install
# the package into a prefix of its own, and check that the installed host
# finds it on TEXPLORE_PLUGIN_PATH with no rebuild: `texplore plugins` names
# the package of each plugin, `texplore reproduce --list` lists its
# experiments, and one of them runs (shortened) through the installed host.
# Then the same package installed into the host's own prefix is found with
# an empty TEXPLORE_PLUGIN_PATH, and a broken manifest is reported, not fatal.
set -euo pipefail

build_tree="" package="" work="" cmake="cmake" ctest="ctest" generator="Ninja" cxx="" flags=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-tree) build_tree="$2"; shift 2 ;;
    --package) package="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --cmake) cmake="$2"; shift 2 ;;
    --ctest) ctest="$2"; shift 2 ;;
    --generator) generator="$2"; shift 2 ;;
    --cxx) cxx="$2"; shift 2 ;;
    --flags) flags="$2"; shift 2 ;;
    *) echo "package.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[[ -n "$build_tree" && -n "$package" && -n "$work" ]] || {
  echo "usage: package.sh --build-tree DIR --package DIR --work DIR [...]" >&2; exit 2; }

fail() { echo "FAIL: $*" >&2; exit 1; }
step() { echo "== $*"; }

rm -rf "$work"
mkdir -p "$work"
prefix="$work/prefix" pkg_prefix="$work/pkg-prefix"
unset TEXPLORE_PLUGIN_PATH

step "install $build_tree into $prefix"
"$cmake" --install "$build_tree" --prefix "$prefix" > "$work/install.log" 2>&1 ||
  { cat "$work/install.log" >&2; fail "cmake --install failed (is the build tree fully built?)"; }
texplore="$prefix/bin/texplore"

step "configure and build the package template against the installed SDK"
configure=("$cmake" -S "$package" -B "$work/build" -G "$generator" -DCMAKE_PREFIX_PATH="$prefix"
  -DCMAKE_BUILD_TYPE=Release)
[[ -n "$cxx" ]] && configure+=(-DCMAKE_CXX_COMPILER="$cxx")
if [[ -n "$flags" ]]; then
  configure+=(-DCMAKE_CXX_FLAGS="$flags" -DCMAKE_MODULE_LINKER_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="$flags")
fi
"${configure[@]}" > "$work/configure.log" 2>&1 || { cat "$work/configure.log" >&2; fail "configuring the package failed"; }
"$cmake" --build "$work/build" -j2 > "$work/build.log" 2>&1 || { cat "$work/build.log" >&2; fail "building the package failed"; }

step "install the package into $pkg_prefix"
"$cmake" --install "$work/build" --prefix "$pkg_prefix" > "$work/pkg-install.log" 2>&1 ||
  { cat "$work/pkg-install.log" >&2; fail "installing the package failed"; }
root="$pkg_prefix/lib/texplore/packages/example_pendulums"
for f in texplore-package.yaml plugins/tx_acrobot.so plugins/tx_pendulum_swingup.so \
         experiments/acrobot_texplore.yaml experiments/pendulum_texplore.yaml docs/README.md; do
  [[ -f "$root/$f" ]] || fail "the installed package lacks $f"
done

export TEXPLORE_PLUGIN_PATH="$pkg_prefix/lib/texplore/packages"
step "texplore plugins names each plugin's package"
listing=$("$texplore" plugins 2>&1) || { echo "$listing" >&2; fail "texplore plugins failed"; }
echo "$listing" | grep -E "acrobot|pendulum|example_pendulums|tabular_model"
for name in acrobot pendulum_swingup; do
  line=$(grep -E "^env +$name " <<< "$listing" || true)
  [[ -n "$line" ]] || fail "texplore plugins does not list $name"
  grep -q " example_pendulums " <<< "$line" || fail "$name is not listed with its package: $line"
done
grep -qE "^learner +m5_tree .* built-in " <<< "$listing" || fail "the built-in plugins are not marked built-in"
grep -q "example_pendulums 1.0.0" <<< "$listing" || fail "the package is not listed under packages:"

step "texplore reproduce --list includes the package's experiments"
list=$("$texplore" reproduce --list 2>&1) || { echo "$list" >&2; fail "reproduce --list failed"; }
grep -E "^example_pendulums/" <<< "$list" || fail "reproduce --list has no example_pendulums/ experiments"
grep -q "^example_pendulums/acrobot_texplore " <<< "$list" || fail "acrobot_texplore is not listed"

step "one of its experiments runs through the installed host (1 trial, 1 episode)"
(cd "$work" && "$texplore" reproduce example_pendulums/pendulum --trials 1 --episodes 1 --output "$work/results/pendulum") \
  > "$work/run.log" 2>&1 || { cat "$work/run.log" >&2; fail "reproduce example_pendulums/pendulum failed"; }
tail -n 3 "$work/run.log"
[[ -s "$work/results/pendulum/episodes.csv" ]] || fail "the package's experiment wrote no episodes.csv"

step "the package's own tests (texplore conform on each environment)"
"$ctest" --test-dir "$work/build" --output-on-failure > "$work/ctest.log" 2>&1 ||
  { cat "$work/ctest.log" >&2; fail "the package's tests failed"; }
tail -n 2 "$work/ctest.log"

step "installed into the host's own prefix, it is found with nothing on TEXPLORE_PLUGIN_PATH"
"$cmake" --install "$work/build" --prefix "$prefix" > "$work/pkg-install2.log" 2>&1 || fail "installing into $prefix failed"
export TEXPLORE_PLUGIN_PATH=
listing=$("$texplore" plugins 2>&1) || fail "texplore plugins failed"
grep -qE "^env +acrobot .* example_pendulums " <<< "$listing" || fail "the host does not find a package in its prefix"

step "a broken manifest is skipped with a warning naming it"
broken="$work/broken/bad_pkg"
mkdir -p "$broken/plugins"
printf 'name: bad pkg\nversion: 1\n' > "$broken/texplore-package.yaml"
out=$(TEXPLORE_PLUGIN_PATH="$work/broken" "$texplore" plugins --problems 2>&1) || fail "texplore plugins failed on a broken package"
grep -q "bad_pkg/texplore-package.yaml: name: expected a package name" <<< "$out" || { echo "$out" >&2; fail "the broken manifest is not reported"; }

echo "drop-in package: OK"
