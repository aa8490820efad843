#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer: builds the clang
# tree of scripts/sanitized_build.sh (build-san/, shared with the fuzzers; any undefined
# behaviour aborts the test), builds that tree's default KB with its own sanitized kbuild (so
# kbuild's import and mining run under the sanitizers too, and the editing tests have a KB and
# skip nothing), then runs every suite through CTest.
#
#   scripts/sanitize.sh [ctest arguments...]      e.g. scripts/sanitize.sh -R Journal
#
# Environment: BUILD_DIR (default build-san), JOBS (default: the number of cores).
# Exit status: 0 when every test passes with no sanitizer report; CTest's otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
export BUILD_DIR="${BUILD_DIR:-build-san}"
JOBS="${JOBS:-$(nproc)}"
bash scripts/sanitized_build.sh

# Reports abort the process; reachable memory of process-wide singletons is not a leak.
export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan.supp}"
"$BUILD_DIR/bin/kbuild" models --quiet > /dev/null
"$BUILD_DIR/bin/kbuild" build > /dev/null
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"$JOBS" --timeout 1800 "$@"
