#!/usr/bin/env bash
# Installs the Debian 12 packages that flexgraph's build, tests, sanitizer and
# fuzzing builds need. Does nothing when all are installed; runs apt-get as
# root, or through sudo otherwise.
set -euo pipefail

packages=(
  build-essential cmake ninja-build
  libeigen3-dev libsuitesparse-dev libmetis-dev libopenblas-dev libtinyxml2-dev libfmt-dev
  nlohmann-json3-dev libcli11-dev libgtest-dev libbenchmark-dev
  zlib1g-dev                           # compressed VTK XML meshes (MeshVTKLoader)
  clang-14 libclang-rt-14-dev          # the asan, fuzz and tsan presets: clang, its sanitizers and libFuzzer
  clang-format-14                      # tools/check-format.sh (ctest format.ClangFormat)
  libbullet-dev                        # contact obstacles (pkg-config bullet-float64)
  python3 python3-matplotlib           # tools/plot-hand-forces.py (Fig. 5), tools/plot-snapshots.py
  python3-dev python3-numpy pybind11-dev python3-pytest  # the Python module (tools/python) and its tests
  libosmesa6-dev libpng-dev            # off-screen snapshots (framework/render)
  libfreetype-dev fonts-dejavu-core    # colour bars' labels (framework/render/ColorBar)
  calculix-ccx                         # ccx: tests/verification/test_calculix_comparison.cpp
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "install-deps: missing ${missing[*]}; run as root or install sudo" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
