#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer: configures and
# builds into build-asan/ with -fsanitize=address,undefined (any undefined behaviour aborts the
# test), builds that tree's default KB with its own sanitized kbuild (so kbuild's import and
# mining run under the sanitizers too, and the editing tests have a KB and skip nothing),
# then runs every suite through CTest.
#
#   scripts/sanitize.sh [ctest arguments...]      e.g. scripts/sanitize.sh -R Journal
#
# Environment: BUILD_DIR (default build-asan), JOBS (default: the number of cores).
# Exit status: 0 when every test passes with no sanitizer report; CTest's otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${BUILD_DIR:-build-asan}"
JOBS="${JOBS:-$(nproc)}"
FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="$FLAGS" -DCMAKE_C_FLAGS="$FLAGS" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DSCENESEER_BUILD_BENCH=OFF >/dev/null
cmake --build "$BUILD_DIR" -j"$JOBS"

# Reports abort the process; reachable memory of process-wide singletons is not a leak.
export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan.supp}"
"$BUILD_DIR/bin/kbuild" models --quiet > /dev/null
"$BUILD_DIR/bin/kbuild" build > /dev/null
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"$JOBS" --timeout 1800 "$@"
