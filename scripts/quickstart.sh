#!/usr/bin/env bash
# The README's first command: install what is missing, build, build the default KB from the
# Debian furniture catalogs, and run the main job on it. Until scene generation lands, the
# main job is the model import plus a query of the model library.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
build/bin/kbuild models
build/bin/kb models "red lamp"
