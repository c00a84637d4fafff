#!/usr/bin/env bash
# Fuzzes each target for its share of SECONDS, starting from the repository's files.
#   tools/fuzz/run-fuzzer.sh BUILD_DIR SECONDS [TARGET...]
# TARGET is scene_loader, trajectory_file, rigid_mass_file, mesh_gmsh, mesh_vtk, mesh_obj or mesh_stl (default: all of them,
# SECONDS split evenly). BUILD_DIR is configured with the "fuzz" or "asan" preset (e.g.
# build/fuzz). New inputs go to BUILD_DIR/fuzz/TARGET/corpus, crashes to
# BUILD_DIR/fuzz/TARGET/artifacts. Fails on a crash, sanitizer report, time-out or
# out-of-memory.
#   scene_loader     every scene (scenes/, tests/data/: .xml, .scn), with a dictionary of their words
#   trajectory_file  the trajectory files (.json, .csv) of tests/data and scenes/
#   rigid_mass_file  the rigid mass files (.rigid) of tests/data
#   mesh_gmsh        the .msh files of tests/data and scenes/
#   mesh_vtk         the .vtk, .vtu and .vtp files of tests/data and scenes/
#   mesh_obj         the .obj files of tests/data and scenes/
#   mesh_stl         the .stl files of tests/data and scenes/
set -euo pipefail

usage() {
  sed -n '3s/^# \{0,1\}//p' "$0" >&2
  exit 2
}
[ $# -ge 2 ] && [[ "$2" =~ ^[0-9]+$ ]] || usage
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "$1" && pwd)
seconds=$2
shift 2
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene_loader trajectory_file rigid_mass_file mesh_gmsh mesh_vtk mesh_obj mesh_stl)
share=$((seconds / ${#targets[@]}))
[ "$share" -ge 1 ] || share=1

# seeds TARGET DIR: copies the target's seed files into DIR, one file per source file.
seeds() {
  local pattern
  case "$1" in
    scene_loader) pattern='.*\.\(xml\|scn\)' ;;
    trajectory_file) pattern='.*\.\(json\|csv\)' ;;
    rigid_mass_file) pattern='.*\.rigid' ;;
    mesh_gmsh) pattern='.*\.msh' ;;
    mesh_vtk) pattern='.*\.\(vtk\|vtu\|vtp\)' ;;
    mesh_obj) pattern='.*\.obj' ;;
    mesh_stl) pattern='.*\.stl' ;;
    *) echo "run-fuzzer: unknown target '$1'" >&2; usage ;;
  esac
  find "$root/scenes" "$root/tests/data" -type f -regex "$pattern" -print0 |
    while IFS= read -r -d '' file; do
      cp "$file" "$2/$(printf '%s' "${file#"$root"/}" | tr '/' '_')"
    done
}

for target in "${targets[@]}"; do
  work="$build/fuzz/$target"
  rm -rf "$work/seeds" "$work/run"
  mkdir -p "$work/seeds" "$work/corpus" "$work/artifacts" "$work/run"
  seeds "$target" "$work/seeds"
  options=()
  if [ "$target" = scene_loader ]; then
    # A dictionary of the tags and attribute names the scenes use.
    {
      printf '"%s"\n' '/>' '</Node>' '<include href=\"' '@' '../' '.indices' 'template=\"' 'name=\"'
      grep -ohE '<[A-Za-z][A-Za-z0-9]*|[A-Za-z_][A-Za-z0-9_.]*="' "$work/seeds"/* | sort -u | sed 's/"/\\"/g; s/.*/"&"/'
    } > "$work/dict"
    options+=(-dict="$work/dict")
  fi
  cmake --build "$build" --target "fuzz_$target"
  echo "run-fuzzer: $target for $share s from $(ls "$work/seeds" | wc -l) seed files"
  # Files the target writes or includes resolve against the run folder, not the repository.
  (cd "$work/run" && "$build/tests/fuzz/fuzz_$target" "$work/corpus" "$work/seeds" "${options[@]}" \
    -max_total_time="$share" -max_len=16384 -timeout=20 -rss_limit_mb=2560 \
    -artifact_prefix="$work/artifacts/" -print_final_stats=1)
done
