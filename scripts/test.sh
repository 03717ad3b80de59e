#!/usr/bin/env bash
# Quick start (b): set up, build, and run the whole test suite (unit tests, and GL tests on
# Mesa's llvmpipe through headless EGL; the window test under Xvfb).
#   scripts/test.sh             RelWithDebInfo build in build/test
#   scripts/test.sh --sanitize  AddressSanitizer + UndefinedBehaviorSanitizer, warnings as
#                               errors, in build/sanitize (CI runs both)
set -euo pipefail
cd "$(dirname "$0")/.."
preset=test
if [ "${1:-}" = "--sanitize" ]; then
  preset=sanitize
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
  export LSAN_OPTIONS="suppressions=$PWD/.ci/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
fi
scripts/setup.sh
cmake --preset "$preset"
cmake --build --preset "$preset"
run_ctest() { xvfb-run -a -s "-screen 0 640x480x24" ctest --preset "$preset" "$@"; }
if [ "$preset" = sanitize ]; then
  # GL tests leave allocations in llvmpipe's JIT code, which LeakSanitizer can neither
  # symbolize nor suppress by library; they run with ASan and UBSan but without leak checks.
  run_ctest -L unit
  ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" run_ctest -L gl
else
  run_ctest
fi
