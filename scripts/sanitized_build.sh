#!/usr/bin/env bash
# One clang build, with AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's coverage
# instrumentation, of everything: the libraries, the tools, every test suite and the fuzz
# targets. scripts/sanitize.sh runs the tests of this tree and scripts/fuzz.sh its fuzzers, so
# CI compiles the sanitized code once. Both call this script; a second call rebuilds nothing.
#
#   scripts/sanitized_build.sh [cmake --build targets...]   (default: everything)
#
# Optimised at -O1 with line tables only (as ASan advises; quicker to compile and link than
# -O2 -g, and stack traces still name lines).
#
# Environment: BUILD_DIR (default build-san), JOBS (default: the number of cores),
# CXX / CC (default clang++ / clang).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${BUILD_DIR:-build-san}"
JOBS="${JOBS:-$(nproc)}"
CXX_COMPILER="${CXX:-clang++}"
C_COMPILER="${CC:-clang}"
if ! command -v "$CXX_COMPILER" >/dev/null; then
  echo "sanitized_build.sh: $CXX_COMPILER not found (apt-get install clang)" >&2
  exit 2
fi
# Any undefined behaviour is fatal; fuzzer-no-link only adds coverage counters, so the test
# binaries link without libFuzzer's main and the fuzz targets add -fsanitize=fuzzer themselves.
FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER="$CXX_COMPILER" -DCMAKE_C_COMPILER="$C_COMPILER" \
  -DCMAKE_CXX_FLAGS="$FLAGS" -DCMAKE_C_FLAGS="$FLAGS" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DSCENESEER_BUILD_TESTS=ON -DSCENESEER_BUILD_FUZZER=ON -DSCENESEER_BUILD_BENCH=OFF >/dev/null
if (($#)); then
  cmake --build "$BUILD_DIR" -j"$JOBS" --target "$@"
else
  cmake --build "$BUILD_DIR" -j"$JOBS"
fi
