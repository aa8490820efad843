#!/usr/bin/env bash
# The studio's browser test on its own: builds what it needs (the generate tool, the page and
# its npm packages, kbuild for the default KB), builds the default KB if missing, then drives
# Debian's chromium with playwright-core (tests/browser/studio_test.mjs). Works from a clean
# clone once scripts/setup.sh has installed the packages. Screenshots go to build/studio-shots/.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build --target generate_tool studio_page kbuild_tool -j"$(nproc)"
if [ ! -f build/kb/default.kb ]; then
  build/bin/kbuild models --quiet >/dev/null
  build/bin/kbuild build >/dev/null
fi
node tests/browser/studio_test.mjs --generate build/bin/generate --kb build/kb/default.kb \
  --modules generate/serve/page/node_modules --out build/studio-shots
echo "browser_test: $(( $(date +%s) - start )) s in all"
