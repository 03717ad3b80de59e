#!/usr/bin/env bash
# Quick start (a): set up, build, render the bundled demo scene into out/demo/ (through the
# clipmap, its terrain package prepared from the DTM into the cache out/cache/ on the first run)
# and prepare its DTM and land cover into the terrain package out/demo/lanjaron-package/; then the
# coastal scene (Kilauea's south coast with its bathymetry and the FFT ocean) into out/demo/coast/,
# and the near-shore scene (São Tomé: DSM, land cover, the shelf, three boats, wakes, a plume and
# spray, a flash ladar and an IR camera; frame 30) into out/demo/sao_tome/.
set -euo pipefail
cd "$(dirname "$0")/.."
export LITTORAL_CACHE_DIR="${LITTORAL_CACHE_DIR:-$PWD/out/cache}"
scripts/setup.sh
cmake --preset release
cmake --build --preset release --target littoral
build/release/src/app/littoral plan data/demo/lanjaron.toml
build/release/src/app/littoral render data/demo/lanjaron.toml --out out/demo
build/release/src/app/littoral plan data/demo/kilauea_coast.toml
build/release/src/app/littoral render data/demo/kilauea_coast.toml --out out/demo/coast
build/release/src/app/littoral plan data/demo/sao_tome_coast.toml
build/release/src/app/littoral render data/demo/sao_tome_coast.toml --frames 30 --out out/demo/sao_tome
rm -rf out/demo/lanjaron-package
build/release/src/app/littoral prep --dem data/lanjaron/cnig_mdt_lanjaron_25m.tif \
  --lcc data/lanjaron/clc2018_lanjaron_25m.tif --legend corine --scene data/demo/lanjaron.toml \
  --licence "DTM: CNIG (via josesamos/clc, MIT); CORINE Land Cover 2018: Copernicus" \
  --out out/demo/lanjaron-package
