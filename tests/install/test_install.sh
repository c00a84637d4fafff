#!/usr/bin/env bash
# The SDK out of tree (tests/install/CMakeLists.txt):
#   test_install.sh headers|sdk BUILD_DIR SOURCE_DIR WORK_DIR CXX launcher=LAUNCHER sanitize=SANITIZERS
# (key=value: CMake drops empty arguments). "headers" compiles every installed
# header on its own; "sdk" checks the package, then builds and runs plugins/example.
set -euo pipefail
mode=$1
shift
build=$1 source=$2 work=$3 cxx=$4 launcher=${5#launcher=} sanitize=${6#sanitize=}

if [ -n "$sanitize" ]; then
  # Skipped in the sanitizer build only. Its libraries carry instrumentation
  # (-fsanitize=$sanitize and the preset's -fsanitize=fuzzer-no-link) that
  # every out-of-tree program linking them must match, and the installed files
  # and the example are the same as in the release build, which runs this test.
  # The loader itself (dlopen, rollback, each error) runs under the sanitizers
  # in unit.PluginLoader.*.
  echo "SKIP: install.$mode runs in the release build; under -fsanitize=$sanitize the loader is covered by unit.PluginLoader"
  exit 77
fi

# The compiler cache makes reruns cheap (the header check is most of the cost).
if [ -z "$launcher" ] && command -v ccache >/dev/null; then launcher=ccache; fi

prefix=$work/prefix
rm -rf "$work"
mkdir -p "$work"
step() { printf '\n== [%3ds] %s\n' "$SECONDS" "$*"; }
configure() { # configure SRC BIN [ARGS...]
  local src=$1 bin=$2
  shift 2
  cmake -S "$src" -B "$bin" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" \
    ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"} "$@" >"$bin.configure.log" 2>&1 ||
    { cat "$bin.configure.log"; return 1; }
}

step "install into $prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
test -x "$prefix/bin/flexgraph"
test -f "$prefix/lib/cmake/flexgraph/flexgraphConfig.cmake"
test -f "$prefix/include/flexgraph/framework/plugin/Plugin.h"
test -f "$prefix/include/flexgraph/framework/testing/ForceFieldChecker.h"
test -d "$prefix/lib/flexgraph/plugins"
test ! -e "$prefix/include/flexgraph/components/contact/BulletShape.h" # a private header
if grep -rlE '#include <(tinyxml2|cholmod|metis|btBulletCollisionCommon|BulletCollision)' "$prefix/include"; then
  echo "FAIL: an installed header includes a private dependency"; exit 1
fi

if [ "$mode" = headers ]; then
  step "every installed header compiles on its own"
  configure "$source/tests/install/headers" "$work/headers"
  cmake --build "$work/headers" -j2 >"$work/headers.log" 2>&1 || { tail -50 "$work/headers.log"; exit 1; }
  echo "PASS: $(ls "$work/headers/tu" | wc -l) headers in ${SECONDS} s"
  exit 0
fi

step "version check: 0.1 is found, 0.2 and 1.0 are refused"
configure "$source/tests/install/version" "$work/version" -DFLEXGRAPH_WANTED=0.1
for wanted in 0.2 1.0; do
  if configure "$source/tests/install/version" "$work/version-$wanted" -DFLEXGRAPH_WANTED=$wanted >/dev/null; then
    echo "FAIL: find_package(flexgraph $wanted) accepted flexgraph 0.1"; exit 1
  fi
  grep -q 'version' "$work/version-$wanted.configure.log"
done

step "plugins/example out of tree"
configure "$source/plugins/example" "$work/example" -DCMAKE_BUILD_TYPE=Release
cmake --build "$work/example" -j2
ctest --test-dir "$work/example" --output-on-failure
cmake --install "$work/example" --prefix "$prefix" >/dev/null
test -f "$prefix/lib/flexgraph/plugins/libFlexgraphExample.so"

scene=$source/plugins/example/scenes/points_on_plane.xml
check_result() { # check_result SUMMARY: every point rests on the plane, sunk by m g / k
  python3 - "$1" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
ys = [p[1] for p in s["states"]["/root/points/dofs"]]
sink = 0.1 * 9.81 / 500
assert len(ys) == 4 and all(abs(y + sink) < 1e-6 for y in ys), f"final y {ys}, expected {-sink}"
r = s["results"]["/root/points/floor"]
assert r["contacts"] == 4 and abs(r["normalForce"] - 4 * 0.981) < 1e-5, r
print(f"points rest at y = {ys} (m g / k = {sink}); plane force {r['normalForce']} N")
PY
}

step "the installed flexgraph runs the scene; RequiredPlugin finds the plugin in the install's plugin folder"
env -u FLEXGRAPH_PLUGIN_PATH "$prefix/bin/flexgraph" run "$scene" --steps 200 --output "$work/run-installed" 2>&1 |
  tee "$work/run-installed.log"
grep -q "plugin 'FlexgraphExample' 1.0.0 loaded: native code from $prefix/lib/flexgraph/plugins/libFlexgraphExample.so" \
  "$work/run-installed.log"
check_result "$work/run-installed/summary.json"

step "found on FLEXGRAPH_PLUGIN_PATH, and listed by flexgraph doc"
FLEXGRAPH_PLUGIN_PATH="$work/example" "$prefix/bin/flexgraph" run "$scene" --steps 200 \
  --output "$work/run-path" 2>&1 | tee "$work/run-path.log"
grep -q "loaded: native code from $work/example/libFlexgraphExample.so" "$work/run-path.log"
check_result "$work/run-path/summary.json"
"$prefix/bin/flexgraph" doc --plugin "$work/example/libFlexgraphExample.so" >"$work/doc.txt"
grep -q "^plugin FlexgraphExample 1.0.0" "$work/doc.txt"
grep -q "penalty stiffness per point (N/m)" "$work/doc.txt"

step "the plugin's bad input is refused with file:line and path"
bad_plane() { # bad_plane ATTRIBUTES EXPECTED
  printf '<Node name="root">\n  <RequiredPlugin pluginName="FlexgraphExample"/>\n  <StaticSolver/> <SparseLDLSolver/>\n  <MechanicalObject position="0 0 0"/>\n  <ExamplePlaneForceField name="floor" %s/>\n</Node>\n' "$1" >"$work/bad.xml"
  if "$prefix/bin/flexgraph" check "$work/bad.xml" >"$work/bad.log" 2>&1; then
    echo "FAIL: PlaneForceField accepted $1"; exit 1
  fi
  grep -F "$work/bad.xml:5: error: /root/floor: " "$work/bad.log" | grep -F "$2" || { cat "$work/bad.log"; exit 1; }
}
bad_plane 'normal="0 0 0"' "normal is the zero vector"
bad_plane 'stiffness="-5"' "bad value for 'stiffness'"
bad_plane 'indices="3"' "index 3 is out of range"

step "without the plugin the scene is refused, naming the paths searched"
mkdir -p "$work/alone"
cp "$scene" "$work/alone/"
if env -u FLEXGRAPH_PLUGIN_PATH "$build/tools/flexgraph/flexgraph" check "$work/alone/points_on_plane.xml" \
  >"$work/alone.log" 2>&1; then
  echo "FAIL: the scene loaded without its plugin"; exit 1
fi
grep -q "plugin 'FlexgraphExample' not found; searched:" "$work/alone.log"
grep -q "flexgraph/plugins/libFlexgraphExample.so" "$work/alone.log"

step "a library beside the scene loads only with --allow-scene-plugins"
cp "$work/example/libFlexgraphExample.so" "$work/alone/"
if env -u FLEXGRAPH_PLUGIN_PATH "$build/tools/flexgraph/flexgraph" check "$work/alone/points_on_plane.xml" \
  >"$work/alone.log" 2>&1; then
  echo "FAIL: the scene loaded native code from its own folder"; exit 1
fi
grep -q "$work/alone/libFlexgraphExample.so is beside the scene but not searched" "$work/alone.log"
env -u FLEXGRAPH_PLUGIN_PATH "$build/tools/flexgraph/flexgraph" check --allow-scene-plugins \
  "$work/alone/points_on_plane.xml" >"$work/alone.log" 2>&1
grep -q "native libraries loaded: 1" "$work/alone.log"
echo "PASS in ${SECONDS} s"
