#!/usr/bin/env bash
# The quality floor of CI: evaluates every gold set (under `full`, or GATE_CONDITION) and fails
# when a figure is worse than tests/data/eval/baseline.json by more than 0.02.
#
#   scripts/eval_gate.sh [--write]    (--write records the baseline instead of checking it)
#
# With ../shared present the KB is built from the three real corpora (build/kb/real.kb, next to
# the default KB so it shares the model store) and the gold sets are ../shared/eval/dev.jsonl,
# ../shared/eval/peer-dev.jsonl and tests/data/eval/*.jsonl, and the
# baseline is tests/data/eval/baseline.json. Without ../shared, the project's own set runs on
# the default KB against tests/data/eval/baseline-default.json.
# Run after scripts/test.sh (it needs build/ and the default KB). The tables and every failed
# check are left in build/eval/table.txt; for pictures, run generate eval with --report.
set -euo pipefail
cd "$(dirname "$0")/.."
B=build/bin
S=../shared
mode="${1:-check}"
# The condition(s) gated: full by default (what the baseline holds; about 1 s of CPU a scene, so
# all six conditions over 338 cases take half an hour on two cores). GATE_CONDITION=all for all.
condition="${GATE_CONDITION:-full}"
mkdir -p build/eval
sets=(tests/data/eval/descriptions.jsonl tests/data/eval/edits.jsonl)
if [ -d "$S/corpora" ] && [ -f "$S/eval/dev.jsonl" ]; then
  kb=build/kb/real.kb
  if [ ! -f "$kb" ] || [ build/kb/default.kb -nt "$kb" ]; then
    cp build/kb/default.kb "$kb.tmp"
    $B/kbuild build "$S/corpora/stanford-ssg" "$S/corpora/sh3d-homes" "$S/corpora/procthor-1k" --kb "$kb.tmp" > /dev/null
    mv "$kb.tmp" "$kb"
  fi
  sets=("$S/eval/dev.jsonl" "$S/eval/peer-dev.jsonl" "${sets[@]}")
  which=real
else
  echo "eval_gate: ../shared is absent: the project's own set on the default KB only"
  kb=build/kb/default.kb
  which=default
fi
baseline=tests/data/eval/baseline.json
[ "$which" = default ] && baseline=tests/data/eval/baseline-default.json
if [ "$mode" = "--write" ]; then
  $B/generate eval "${sets[@]}" --kb "$kb" --condition "$condition" --write-baseline "$baseline" > build/eval/table.txt
  sed -n '/^total/,/^  /p' build/eval/table.txt | head -8
  echo "eval_gate: wrote $baseline"
  exit 0
fi
if [ ! -f "$baseline" ]; then
  echo "eval_gate: SKIPPED: no baseline $baseline recorded for this KB (record one with --write)"
  exit 0
fi
rc=0
$B/generate eval "${sets[@]}" --kb "$kb" --condition "$condition" --baseline "$baseline" > build/eval/table.txt || rc=$?
sed -n '/^total/,/^  /p' build/eval/table.txt | head -8
exit $rc
