#!/usr/bin/env bash
# The README's test command: build, build the default KB (the end-to-end tests of generation
# and editing run on it; unchanged inputs are reused, so this is quick after the first time)
# and the KB from the real corpora when ../shared has them, then run every test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/bin/kbuild models --quiet > /dev/null
build/bin/kbuild build > /dev/null
# The KB from the three real corpora, for the tests of model choice (skipped without them).
if [ -d ../shared/corpora/stanford-ssg ]; then
  cp build/kb/default.kb build/kb/real.kb
  build/bin/kbuild build ../shared/corpora/stanford-ssg ../shared/corpora/sh3d-homes \
    ../shared/corpora/procthor-1k --kb build/kb/real.kb > /dev/null
fi
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 600
