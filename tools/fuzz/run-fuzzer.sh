#!/usr/bin/env bash
# Fuzzes the scene loader for SECONDS, starting from every scene in the
# repository (scenes/ and tests/data/, .xml and .scn).
#   tools/fuzz/run-fuzzer.sh BUILD_DIR SECONDS
# BUILD_DIR is configured with the "fuzz" or "asan" preset (e.g. build/fuzz). New inputs
# go to BUILD_DIR/fuzz/corpus, crashes to BUILD_DIR/fuzz/artifacts. Fails on a
# crash, sanitizer report, time-out or out-of-memory.
set -euo pipefail

if [ $# -ne 2 ] || ! [[ "$2" =~ ^[0-9]+$ ]]; then
  sed -n '4s/^# \{0,1\}//p' "$0" >&2
  exit 2
fi
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "$1" && pwd)
seconds=$2

cmake --build "$build" --target fuzz_scene_loader
fuzzer="$build/tests/fuzz/fuzz_scene_loader"
work="$build/fuzz"
rm -rf "$work/seeds" "$work/run"
mkdir -p "$work/seeds" "$work/corpus" "$work/artifacts" "$work/run"

# The seeds, one file per scene, and a dictionary of the tags and attribute names they use.
find "$root/scenes" "$root/tests/data" -type f \( -name '*.xml' -o -name '*.scn' \) -print0 |
  while IFS= read -r -d '' scene; do
    cp "$scene" "$work/seeds/$(printf '%s' "${scene#"$root"/}" | tr '/' '_')"
  done
{
  printf '"%s"\n' '/>' '</Node>' '<include href=\"' '@' '../' '.indices' 'template=\"' 'name=\"'
  grep -ohE '<[A-Za-z][A-Za-z0-9]*|[A-Za-z_][A-Za-z0-9_.]*="' "$work/seeds"/* | sort -u | sed 's/"/\\"/g; s/.*/"&"/'
} > "$work/scene.dict"
echo "run-fuzzer: $(ls "$work/seeds" | wc -l) seed scenes, $(wc -l < "$work/scene.dict") dictionary entries"

# Includes written by the fuzzer resolve against the run folder, not the repository.
cd "$work/run"
"$fuzzer" "$work/corpus" "$work/seeds" \
  -dict="$work/scene.dict" -max_total_time="$seconds" -max_len=16384 \
  -timeout=20 -rss_limit_mb=2560 -artifact_prefix="$work/artifacts/" \
  -print_final_stats=1
