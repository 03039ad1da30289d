#!/usr/bin/env bash
# Installs what is missing (Debian packages), then configures and builds pitch.
#   tools/build.sh            release build in build/release (the default)
#   tools/build.sh asan       AddressSanitizer + UBSan build in build/asan
#   tools/build.sh debug      debug build in build/debug
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
bash tools/install-deps.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
echo "build: build/$preset ready (pitch is build/$preset/pitch)"
