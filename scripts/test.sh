#!/usr/bin/env bash
# The README's test command: build, build the default KB (the end-to-end tests of generation
# and editing run on it; unchanged inputs are reused, so this is quick after the first time),
# then run every test suite through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/bin/kbuild models --quiet > /dev/null
build/bin/kbuild build > /dev/null
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 600
