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
# Every report of every process goes to a file here too: a report in a
# child whose failure a test expects (a refused input's exit 2) would
# otherwise pass unseen. A child stopped at its memory limit (ASan's soft
# RSS limit, harness/child_process.cpp) is the test's to judge, not a report.
export DELPSC_SANITIZER_REPORTS="$PWD/$BUILD_DIR/sanitizer-reports"
rm -rf "$DELPSC_SANITIZER_REPORTS"
check_reports() {
  local found=0 f
  for f in "$DELPSC_SANITIZER_REPORTS"/report.*; do
    [ -e "$f" ] || continue
    if grep -qE 'soft_rss_limit|rss limit exhausted|out of memory' "$f" &&
       ! grep -qE 'heap-buffer|stack-buffer|use-after|double-free|runtime error|detected memory leaks' "$f"; then continue; fi
    echo "sanitizer report (from a process whose exit a test may have expected): $f" >&2
    cat "$f" >&2
    found=1
  done
  return $found
}
if [ "$sanitize" = ci ]; then
  bash scripts/build-sanitize.sh "$BUILD_DIR" --target sanitize_ci
  source scripts/sanitizer/env.sh
  rc=0
  (cd "$BUILD_DIR" && ctest --output-on-failure -j "$(nproc)" -L sanitize_ci "$@") || rc=$?
  check_reports || rc=1
  exit $rc
fi
bash scripts/build-sanitize.sh "$BUILD_DIR"
source scripts/sanitizer/env.sh
# The corpus, slow and slurm labels are wall-clock-heavy runs of the same code
# the unit and property tests already reach; under the sanitizers they would
# take hours on 2 cores.
rc=0
(cd "$BUILD_DIR" && ctest --output-on-failure -j "$(nproc)" -L 'unit|property' "$@") || rc=$?
check_reports || rc=1
exit $rc
