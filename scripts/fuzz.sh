#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (address and undefined-behaviour sanitizers) and runs
# each for a fixed time: the text parser and every reader of outside files.
#
#   scripts/fuzz.sh [seconds-per-target] [target...]   (default 15; or FUZZ_SECONDS)
#
# Targets: parser (texts), ssg, sh3d (Home.xml), procthor, scene_json (kbuild's corpus reader),
# scene_file (generate's scene reader), manifest (models.json), obj, journal (the edit journal).
# Environment: BUILD_DIR (default build-san, shared with scripts/sanitize.sh), JOBS (default 2),
# CXX (default clang++).
# Seeds: tests/data/fuzz/<target>/, data/scenes/*.json for the scene readers, the texts of
# tests/data/parser_regression.jsonl for the parser. Exit status: 0 when every run ends without
# a crash, leak, timeout or sanitizer report; else 1 after all have run (each crashing input
# is left in $BUILD_DIR/fuzz-artifacts/<target>/).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_TO_RUN="${1:-${FUZZ_SECONDS:-15}}"
(($#)) && shift
TARGETS=(parser ssg sh3d procthor scene_json scene_file manifest obj journal)
(($#)) && TARGETS=("$@")
export BUILD_DIR="${BUILD_DIR:-build-san}"
export JOBS="${JOBS:-2}"

# Phase: build (the sanitized tree of scripts/sanitized_build.sh; nothing to do after sanitize.sh).
BINARIES=()
for t in "${TARGETS[@]}"; do BINARIES+=("${t}_fuzzer"); done
bash scripts/sanitized_build.sh "${BINARIES[@]}"

# Phase: seeds, one folder per target.
seeds_of() {
  local target="$1" dir="$BUILD_DIR/fuzz-seeds/$1"
  rm -rf "$dir"
  mkdir -p "$dir"
  case "$target" in
    parser)
      local n=0
      grep -o '"text": "[^"]*"' tests/data/parser_regression.jsonl | sed 's/^"text": "//; s/"$//' |
        while IFS= read -r text; do
          printf '%s' "$text" > "$dir/seed$(printf '%03d' "$n")"
          n=$((n + 1))
        done ;;
    scene_json|scene_file) cp data/scenes/*.json "$dir/" ;;
    *) cp tests/data/fuzz/"$target"/* "$dir/" ;;
  esac
  echo "$dir"
}

# Undefined behaviour stops a run like a crash does.
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"

# Phase: run each for the same fixed time. -max_len bounds one input; -timeout catches hangs;
# leaks of the process-wide dictionaries are reachable, not lost, so leak detection stays on.
failed=()
for t in "${TARGETS[@]}"; do
  seeds="$(seeds_of "$t")"
  corpus="$BUILD_DIR/fuzz-corpus/$t"
  artifacts="$BUILD_DIR/fuzz-artifacts/$t/"
  mkdir -p "$corpus" "$artifacts"
  echo "== $t: ${SECONDS_TO_RUN} s"
  start=$(date +%s)
  if ! "$BUILD_DIR/bin/${t}_fuzzer" "$corpus" "$seeds" \
      -max_total_time="$SECONDS_TO_RUN" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="$artifacts" -print_final_stats=1 2> "$BUILD_DIR/fuzz-$t.log"; then
    failed+=("$t")
    tail -40 "$BUILD_DIR/fuzz-$t.log" >&2
  fi
  grep -E "stat::number_of_executed_units|Done [0-9]+ runs" "$BUILD_DIR/fuzz-$t.log" | tail -1 || true
  echo "   took $(( $(date +%s) - start )) s"
done
if ((${#failed[@]})); then
  echo "fuzz.sh: failed: ${failed[*]} (inputs in $BUILD_DIR/fuzz-artifacts/)" >&2
  exit 1
fi
echo "fuzz.sh: ${#TARGETS[@]} targets, ${SECONDS_TO_RUN} s each, no failure"
