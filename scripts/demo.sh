#!/usr/bin/env bash
# Quick start (a): set up, build, and render the bundled demo scene into out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release
cmake --build --preset release --target littoral
build/release/src/app/littoral plan data/demo/lanjaron.toml
build/release/src/app/littoral render data/demo/lanjaron.toml --out out/demo
