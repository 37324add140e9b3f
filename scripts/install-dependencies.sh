#!/usr/bin/env bash
# Installs, from Debian 12's own packages, everything Foresight needs to build, test, plot and
# view runs.
# Run as root. Does nothing (and needs no network) when everything is already installed.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git clang-format
  libeigen3-dev libceres-dev libnlopt-cxx-dev
  libboost-dev libboost-filesystem-dev
  libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
  libmuparser-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcsv-dev zlib1g-dev
  python3 python3-matplotlib python3-numpy python3-pil
  # foresight view: three.js r111 (inlined into its pages at build time) and, for its test,
  # a headless browser
  libjs-three chromium
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-dependencies: all ${#packages[@]} packages are installed"
  exit 0
fi
echo "install-dependencies: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
