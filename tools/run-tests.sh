#!/usr/bin/env bash
# Installs the dependencies, builds the release preset and runs its tests.
#   tools/run-tests.sh          release build + ctest
#   tools/run-tests.sh --full   also the asan preset (build + ctest) and 60 s of fuzzing with it (7 targets),
#                               and the tsan preset (the threaded tests' programs only, and those tests)
# Exits non-zero on any failure.
set -euo pipefail

usage() { sed -n '2,6s/^# \{0,1\}//p' "$0"; }
full=0
for arg in "$@"; do
  case "$arg" in
    --full) full=1 ;;
    -h|--help) usage; exit 0 ;;
    *) usage >&2; exit 2 ;;
  esac
done

cd "$(dirname "$0")/.."
started=$SECONDS
phase() { printf '\n=== [%4ds] %s\n' $((SECONDS - started)) "$*"; }

phase "dependencies"
bash tools/install-deps.sh

# Builds and tests one preset.
build_and_test() {
  phase "$1: configure"
  cmake --preset "$1"
  phase "$1: build"
  cmake --build --preset "$1"
  phase "$1: test"
  ctest --preset "$1"
}

build_and_test release
if [ "$full" -eq 1 ]; then
  # The asan build also holds the fuzz targets (see CMakePresets.json): no separate fuzz build.
  build_and_test asan
  phase "asan: 60 s of fuzzing, split among the targets (scenes, trajectories, rigid mass files, Gmsh, VTK, OBJ and STL meshes)"
  bash tools/fuzz/run-fuzzer.sh build/asan 60
  # The tsan build preset builds only the programs of the threaded tests.
  build_and_test tsan
fi
phase "all passed"
