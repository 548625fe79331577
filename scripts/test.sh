#!/usr/bin/env bash
# README's test command: installs what is missing, builds, runs the whole suite.
# Extra arguments go to ctest (e.g. -L unit, -LE slow).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
BUILD_DIR=${BUILD_DIR:-build}
cd "$BUILD_DIR" && ctest --output-on-failure -j "$(nproc)" "$@"
