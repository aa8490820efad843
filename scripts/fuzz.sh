#!/usr/bin/env bash
# Builds the text parser's libFuzzer target with clang and runs it for a fixed time.
#
#   scripts/fuzz.sh [seconds]        (default 30; or FUZZ_SECONDS)
#
# Environment: BUILD_DIR (default build-fuzz), JOBS (default 2), CXX (default clang++).
# Seeds are the texts of tests/data/parser_regression.jsonl. Exit status: 0 when the run
# ends without a crash, leak, timeout or sanitizer report; libFuzzer's status otherwise
# (the crashing input is left in $BUILD_DIR/fuzz-artifacts/).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_TO_RUN="${1:-${FUZZ_SECONDS:-30}}"
BUILD_DIR="${BUILD_DIR:-build-fuzz}"
JOBS="${JOBS:-2}"
CXX_COMPILER="${CXX:-clang++}"
C_COMPILER="${CC:-clang}"
if ! command -v "$CXX_COMPILER" >/dev/null; then
  echo "fuzz.sh: $CXX_COMPILER not found (apt-get install clang)" >&2
  exit 2
fi
SANITIZE="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER="$CXX_COMPILER" -DCMAKE_C_COMPILER="$C_COMPILER" \
  -DCMAKE_CXX_FLAGS="$SANITIZE" -DCMAKE_C_FLAGS="$SANITIZE" \
  -DSCENESEER_BUILD_FUZZER=ON -DSCENESEER_BUILD_TESTS=OFF -DSCENESEER_BUILD_BENCH=OFF >/dev/null
cmake --build "$BUILD_DIR" --target parser_fuzzer -j "$JOBS"

SEEDS="$BUILD_DIR/fuzz-seeds"
CORPUS="$BUILD_DIR/fuzz-corpus"
ARTIFACTS="$BUILD_DIR/fuzz-artifacts/"
mkdir -p "$SEEDS" "$CORPUS" "$ARTIFACTS"
n=0
grep -o '"text": "[^"]*"' tests/data/parser_regression.jsonl | sed 's/^"text": "//; s/"$//' |
  while IFS= read -r text; do
    printf '%s' "$text" > "$SEEDS/seed$(printf '%03d' "$n")"
    n=$((n + 1))
  done
# -max_len bounds one input; -timeout catches hangs; leaks of the process-wide dictionaries
# are reachable, not lost, so leak detection stays on.
exec "$BUILD_DIR/bin/parser_fuzzer" "$CORPUS" "$SEEDS" \
  -max_total_time="$SECONDS_TO_RUN" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$ARTIFACTS" -print_final_stats=1
