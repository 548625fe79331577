#!/usr/bin/env bash
# Configures and builds (Release) into build/. Uses both cores and ccache.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
# Paths below the checkout are hashed relative to it, so a fresh clone in
# another folder (CI) reuses this machine's ccache.
export CCACHE_BASEDIR="$PWD"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)"
