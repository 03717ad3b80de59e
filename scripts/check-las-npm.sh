#!/usr/bin/env bash
# Reads a rendered frame's LAS 1.4 point cloud with an independent reader, the npm package
# `copc` (installed into build/npm; needs the npm registry), next to its PLY twin
# (tests/points/read_las_with_copc.mjs). Not part of the CI suite, which must not need the
# network: the suite's own reader (tests/points/las_test_reader.hpp) checks the layout there.
#   scripts/check-las-npm.sh [SCENE]   default: a six-frame ladar scenario over the Lanjaron DTM
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset test
cmake --build --preset test --target littoral
mkdir -p build/npm
(cd build/npm && npm install --no-audit --no-fund copc@0.0.8 > /dev/null)
out=build/npm/frames
scene=${1:-build/npm/scene.toml}
if [ $# -eq 0 ]; then
  cat > "$scene" <<TOML
[scene]
name = "las-check"
anchor = { lat_deg = 36.958, lon_deg = -3.459, height_m = 0.0 }
[terrain]
dem = "$PWD/data/lanjaron/cnig_mdt_lanjaron_25m.tif"
resolution_m = 100.0
[[sensor]]
name = "ladar"
width_px = 64
height_px = 48
fov_x_deg = 40.0
position = { lat_deg = 36.950, lon_deg = -3.465, height_m = 3000.0 }
orientation = { heading_deg = 30.0, pitch_deg = -60.0 }
[sensor.ladar]
subsamples = 2
[output]
points = ["las", "ply"]
TOML
fi
build/test/src/app/littoral -q render "$scene" --out "$out"
cp tests/points/read_las_with_copc.mjs build/npm/  # ES modules resolve packages beside the script
for las in "$out"/*_points.las; do node build/npm/read_las_with_copc.mjs "$las" "${las%.las}.ply"; done
