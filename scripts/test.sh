#!/usr/bin/env bash
# README's test command: installs what is missing, builds, runs the whole suite.
# Extra arguments go to ctest (e.g. -L unit, -LE slow).
#
# --sanitize: builds the whole suite with clang-14, AddressSanitizer and UBSan
# (-DDELPSC_SANITIZE=ON, which also builds the libFuzzer harnesses of
# tests/fuzz_readers) into build-asan/ and runs the unit and property labels
# under it. Any sanitizer report (ASan, LeakSanitizer, UBSan) ends its test
# with a failure. BUILD_DIR overrides the folder.
# --sanitize-ci: the part .ci/run affords (DEVELOPERS.md): builds only the
# target sanitize_ci (delpsc, the psc, cli and report unit tests, fuzz_replay
# and the harnesses) into the same tree and runs its label, sanitize_ci.
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=0
case "${1:-}" in
  --sanitize) sanitize=1; shift ;;
  --sanitize-ci) sanitize=ci; shift ;;
esac
bash scripts/setup.sh
if [ "$sanitize" = 0 ]; then
  bash scripts/build.sh
  BUILD_DIR=${BUILD_DIR:-build}
  cd "$BUILD_DIR" && ctest --output-on-failure -j "$(nproc)" "$@"
  exit
fi

BUILD_DIR=${BUILD_DIR:-build-asan}
if [ "$sanitize" = ci ]; then
  bash scripts/build-sanitize.sh "$BUILD_DIR" --target sanitize_ci
  source scripts/sanitizer/env.sh
  cd "$BUILD_DIR" && ctest --output-on-failure -j "$(nproc)" -L sanitize_ci "$@"
  exit
fi
bash scripts/build-sanitize.sh "$BUILD_DIR"
source scripts/sanitizer/env.sh
# The corpus, slow and slurm labels are wall-clock-heavy runs of the same code
# the unit and property tests already reach; under the sanitizers they would
# take hours on 2 cores.
cd "$BUILD_DIR" && ctest --output-on-failure -j "$(nproc)" -L 'unit|property' "$@"
