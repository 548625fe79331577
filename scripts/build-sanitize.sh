#!/usr/bin/env bash
# Configures and builds the sanitizer tree (default build-asan/): clang-14,
# ASan + UBSan (reports abort), libFuzzer coverage and the fuzz_NAME harnesses.
# -O1 with line tables: readable stack traces at a bearable build and run time.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${1:-build-asan}
export CCACHE_BASEDIR="$PWD"
# -gline-tables-only puts the build folder into the objects' debug info, and
# ccache then hashes the folder: a clone would miss every entry. Line tables
# naming another checkout's folder are harmless for symbolizing reports.
export CCACHE_NOHASHDIR=1
CC=clang-14 CXX=clang++-14 cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DDELPSC_SANITIZE=ON \
  -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG -gline-tables-only" -DCMAKE_C_FLAGS_RELEASE="-O1 -DNDEBUG" >/dev/null
cmake --build "$BUILD_DIR" -j "${JOBS:-$(nproc)}" "${@:2}"
