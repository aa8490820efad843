#!/usr/bin/env bash
# The install-and-consume test (CTest Install.ConsumerBuildsAgainstTheInstalledPrefix):
# installs the build tree into a temporary prefix, runs the installed tools (--version, and a
# parse that must find the installed data, not the source tree's), then configures and builds
# tests/install_consumer against the prefix with find_package(SceneSeer) and links the same
# object again through pkg-config's sceneseer-kb. The consumer is compiled and linked with the
# flags the project was built with, so a sanitized tree (scripts/sanitize.sh) links its
# sanitized archive with the sanitizer runtime rather than failing or being skipped.
#
#   install_test.sh BUILD_DIR WORK_DIR CXX CXX_FLAGS EXE_LINKER_FLAGS VERSION [KB]
set -euo pipefail
build=$1 work=$2 cxx=$3 cxxflags=$4 ldflags=$5 version=$6 kb=${7:-}
src=$(cd "$(dirname "$0")" && pwd)
fail() { echo "install_test: $*" >&2; exit 1; }

rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log" || fail "cmake --install failed (see $work/install.log)"

# The installed tools find their data under the prefix, and an installed tool's default KB
# is the user's XDG data folder (there is none there, so parse falls back to the taxonomy).
unset SCENESEER_KB SCENESEER_DATA SCENESEER_STUDIO_PAGE
export XDG_DATA_HOME=$work/xdg
for tool in generate kbuild kb kbuild-mpi; do
  [ -x "$prefix/bin/$tool" ] || { [ "$tool" = kbuild-mpi ] && continue; fail "$prefix/bin/$tool not installed"; }
  out=$("$prefix/bin/$tool" --version) || fail "$tool --version failed"
  first=$(head -n1 <<< "$out")
  [ "$first" = "$tool (SceneSeer) $version" ] || fail "$tool --version printed '$first'"
  grep -qx "data: $prefix/share/sceneseer/data" <<< "$out" || fail "$tool --version: data not under the prefix: $out"
  grep -qx "default KB: $XDG_DATA_HOME/sceneseer/default.kb" <<< "$out" || fail "$tool --version: default KB: $out"
done
echo "installed: $(head -n1 <<< "$("$prefix/bin/generate" --version)")"
[ -f "$prefix/share/sceneseer/schema/kb.sql" ] || fail "schema not installed"
[ -f "$prefix/share/sceneseer/data/taxonomy.tsv" ] || fail "data not installed"
# The studio page, when the build made it (build/studio/ by default).
if [ -f "$build/studio/index.html" ]; then
  [ -f "$prefix/share/sceneseer/studio/index.html" ] || fail "the studio page was built but not installed"
fi
parsed=$("$prefix/bin/generate" parse "There is a couch." --json) || fail "installed generate parse failed"
grep -q '"sofa"' <<< "$parsed" || fail "installed generate parse did not map couch to sofa: $parsed"

# A consumer project through the CMake package.
cmake -S "$src" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_CXX_FLAGS="$cxxflags" -DCMAKE_EXE_LINKER_FLAGS="$ldflags" > "$work/consumer.log" 2>&1 ||
  { cat "$work/consumer.log" >&2; fail "the consumer did not configure against $prefix"; }
cmake --build "$work/consumer" >> "$work/consumer.log" 2>&1 ||
  { cat "$work/consumer.log" >&2; fail "the consumer did not build against $prefix"; }
"$work/consumer/consumer" "$version" $kb || fail "the CMake consumer failed"

# The same object linked through pkg-config.
pc=$(find "$prefix" -name sceneseer-kb.pc | head -n1)
[ -n "$pc" ] || fail "sceneseer-kb.pc not installed"
export PKG_CONFIG_PATH=$(dirname "$pc")
pkg-config --cflags sceneseer-kb | grep -q -- "-I$prefix/" || fail "pkg-config --cflags: $(pkg-config --cflags sceneseer-kb)"
object=$(find "$work/consumer" -name 'consumer.cpp.o' | head -n1)
# shellcheck disable=SC2046,SC2086
"$cxx" $cxxflags "$object" $(pkg-config --libs sceneseer-kb) $ldflags -o "$work/consumer-pc" ||
  fail "the consumer did not link with pkg-config --libs sceneseer-kb"
"$work/consumer-pc" "$version" > /dev/null || fail "the pkg-config consumer failed"
rm -rf "$prefix"  # 600 MB of archives and binaries; kept only when a check failed
echo "install_test: ok"
