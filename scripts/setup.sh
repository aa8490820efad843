#!/usr/bin/env bash
# Installs every dependency of the project from Debian's packages. Idempotent: packages that
# are already installed are left alone, so CI and a fresh machine run the same script.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libcgal-dev libflann-dev liblz4-dev libopenmesh-dev libtinygltf-dev libembree-dev
  libsqlite3-dev nlohmann-json3-dev libcli11-dev libzip-dev libpugixml-dev libstb-dev
  libtinyobjloader-dev libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev libedit-dev
  wordnet-dev wordnet-base liblink-grammar-dev link-grammar-dictionaries-en
  zlib1g-dev
  libopenmpi-dev openmpi-bin
  sweethome3d-furniture
  libcpp-httplib-dev chromium
)

# The studio's page is built from npm packages (three.js): Node.js and npm, from Debian unless
# a Node.js with its own npm is already installed (a nodesource build bundles npm).
if ! command -v npm >/dev/null 2>&1; then packages+=(nodejs npm); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd="sudo"; fi
  $sudo_cmd env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $sudo_cmd env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi
