#!/usr/bin/env bash
# Installs the Debian 12 packages pitch needs to build, test and run.
# Idempotent and non-interactive; run as root (or with sudo available).
# Nothing is downloaded from anywhere but Debian's package archive.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libbox2d-dev libeigen3-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev libpng-dev libfreetype-dev fonts-dejavu-core
  libcli11-dev nlohmann-json3-dev libboost-math-dev
  libopenmpi-dev openmpi-bin
  clang-14 libclang-rt-14-dev clang-format
  pybind11-dev python3-dev python3-numpy python3-pytest python3-torch
  chromium nodejs
  libxml2-utils python3-junitparser
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# The browser tests' driver comes from the npm registry (tests/browser/); Debian's npm package
# only where npm did not come with nodejs (a nodejs from elsewhere ships its own).
command -v npm >/dev/null || missing+=(npm)

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
