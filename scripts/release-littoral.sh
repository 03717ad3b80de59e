#!/usr/bin/env bash
# Sets up the machine (scripts/setup.sh), configures and builds the release `littoral`, and
# prints the binary's path on stdout (everything else goes to stderr), for the scripts that run
# it: `littoral=$(scripts/release-littoral.sh)`.
set -euo pipefail
cd "$(dirname "$0")/.."
{
  scripts/setup.sh
  cmake --preset release >/dev/null
  cmake --build --preset release --target littoral
} >&2
echo "$PWD/build/release/src/app/littoral"
