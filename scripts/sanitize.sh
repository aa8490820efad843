#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer: builds the clang
# tree of scripts/sanitized_build.sh (build-san/, shared with the fuzzers; any undefined
# behaviour aborts the test), gives that tree a default KB (the plain build's model library when
# there is one, priors mined by the sanitized kbuild, so the editing tests have a KB and skip
# nothing), then runs every suite through CTest.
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
# The model library: the plain build's when scripts/test.sh has made it (the same code made
# it; importing all 665 models again under ASan takes a quarter of an hour on two cores, and
# Tools.ImportOfARealCatalogAnswersModelQueries imports a real catalog under the sanitizers
# anyway); otherwise imported here. The priors are always mined here, by the sanitized kbuild.
if [ -f build/kb/default.kb ] && [ -d build/kb/models ]; then
  mkdir -p "$BUILD_DIR/kb"
  rm -rf "$BUILD_DIR/kb/models" "$BUILD_DIR/kb/default.kb"
  cp -a build/kb/models "$BUILD_DIR/kb/models"
  cp build/kb/default.kb "$BUILD_DIR/kb/default.kb"
else
  "$BUILD_DIR/bin/kbuild" models --quiet > /dev/null
fi
"$BUILD_DIR/bin/kbuild" build > /dev/null
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"$JOBS" --timeout 1800 "$@"
