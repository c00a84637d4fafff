#!/usr/bin/env bash
# The main job: installs what is missing, builds flexgraph (Release) and runs
# the teaching scene, writing output/hanging_chain/summary.json and VTK frames
# (ParaView: open output/hanging_chain/chain.pvd).
set -euo pipefail
cd "$(dirname "$0")/.."

tools/install-deps.sh
cmake --preset release
cmake --build --preset release --target flexgraph

scene=scenes/examples/hanging_chain.xml
output=output/hanging_chain
build/release/tools/flexgraph/flexgraph run "$scene" --steps 300 --output "$output"
echo "frames: $(ls "$output"/*.vtu | wc -l) VTK files in $output"
