#!/usr/bin/env bash
# Generates a scene with the real tool and runs the Khronos validator on its GLB (0 errors and
# 0 warnings wanted), after an edit too (a vase under the table). Exit 77: no KB (skipped).
# validate_scene_glb.sh GENERATE_TOOL KB NODE_MODULES
set -euo pipefail
generate=$1 kb=$2 modules=$3
[ -f "$kb" ] || { echo "SKIPPED: no KB at $kb"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
here=$(dirname "$0")
"$generate" "There is a living room with a sofa, a coffee table and a lamp." --kb "$kb" -o "$dir" --no-preview -q
node "$here/validate_glb.mjs" "$dir/scene.glb" --modules "$modules"
"$generate" edit "$dir/scene.json" --kb "$kb" --command "put a vase on the table" --json >/dev/null
node "$here/validate_glb.mjs" "$dir/scene.glb" --modules "$modules"
