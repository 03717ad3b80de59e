#!/usr/bin/env bash
# Accepts the images a failed golden test wrote (build/<preset>/test-output/golden/*.actual.exr)
# as the new goldens in tests/golden/. Look at them first: they become the reference.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build/test}"
shopt -s nullglob
accepted=0
for actual in "$build"/test-output/golden/*.actual.exr; do
  name=$(basename "$actual" .actual.exr)
  cp "$actual" "tests/golden/$name.exr"
  echo "accepted tests/golden/$name.exr"
  accepted=$((accepted + 1))
done
[ "$accepted" -gt 0 ] || { echo "no actual images under $build/test-output/golden"; exit 1; }
