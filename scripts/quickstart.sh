#!/usr/bin/env bash
# The README's first command: install what is missing, build, build the default KB (the
# Debian furniture catalogs plus priors mined from the embedded corpus data/scenes), and run
# the main job on it. Until scene generation lands, the main job is the KB build plus
# queries of the model library and the priors.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
build/bin/kbuild models
build/bin/kbuild build
build/bin/kb models "red lamp"
build/bin/kb stats cup
