#!/usr/bin/env bash
# kbuild-mpi on 2 ranks gives the single-process KB: builds the embedded corpus into two copies
# of the default KB (once with `kbuild build`, once under mpirun) with a sample cap below some
# keys' counts, and compares the canonical dumps. Skipped (77) without the default KB.
# Usage: mpi_build_test.sh KBUILD KBUILD_MPI MPIEXEC DEFAULT_KB
set -euo pipefail
kbuild=$1 kbuild_mpi=$2 mpiexec=$3 kb=$4
[ -f "$kb" ] || { echo "SKIPPED: $kb absent (build it with kbuild models and kbuild build)"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp "$kb" "$dir/single.kb"
cp "$kb" "$dir/mpi.kb"
"$kbuild" build --kb "$dir/single.kb" --threads 1 --relpos-cap 50 > /dev/null
root=()
if [ "$(id -u)" -eq 0 ]; then root=(--allow-run-as-root); fi
# Under the sanitizers (scripts/sanitize.sh), leak checking is off for the MPI ranks only: OpenMPI
# keeps allocations for the life of the process. The merge code itself is leak-checked by the
# kbuild_tests that merge shards.
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
"$mpiexec" "${root[@]}" --oversubscribe -np 2 "$kbuild_mpi" build --kb "$dir/mpi.kb" --relpos-cap 50
"$kbuild" dump "$dir/single.kb" > "$dir/single.dump"
"$kbuild" dump "$dir/mpi.kb" > "$dir/mpi.dump"
grep -q '^relpos_samples|' "$dir/mpi.dump"
diff "$dir/single.dump" "$dir/mpi.dump"
echo "same KB from 1 process and 2 MPI ranks ($(wc -l < "$dir/mpi.dump") dump lines)"
