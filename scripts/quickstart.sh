#!/usr/bin/env bash
# The README's first command: install what is missing, build, build the default KB (the
# Debian furniture catalogs plus priors mined from the embedded corpus data/scenes), and run
# the main job on it: a scene from a sentence, written to out/ (scene.json, scene.glb,
# preview.png).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
build/bin/kbuild models
build/bin/kbuild build
build/bin/generate "There is a dining table with a cake." -o out/
