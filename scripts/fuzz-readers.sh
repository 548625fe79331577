#!/usr/bin/env bash
# Coverage-guided fuzzing of every reader (issue 15): runs each libFuzzer
# harness of tests/fuzz_readers for MINUTES (fractions allowed: 0.5 is 30 s)
# under ASan + UBSan, from its seeds (tests/fuzz_readers/seeds, the corpus and
# the fixtures) and the corpus grown by earlier runs.
#
#   bash scripts/fuzz-readers.sh MINUTES [HARNESS...]
#
# Builds what it needs in build-asan/ (scripts/build-sanitize.sh; BUILD_DIR
# overrides). Two harnesses run at once (FUZZ_JOBS). FUZZ_SEED fixes
# libFuzzer's seed (default: a new one each run): from the same corpus the
# same code is then mutated the same way, so a finding comes back on the
# next run (.ci/run sets it). Prints, per harness, the
# executions, coverage (libFuzzer's cov: and ft:) and exec/s; exits 1 when a
# harness found a crash, a leak, a timeout or undefined behaviour: the input is
# in build-asan/fuzz/NAME/findings/; keep it in tests/fuzz_readers/findings/NAME/
# (fuzz_replay.NAME replays it in every build) and fix the reader.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
if [ $# -lt 1 ]; then
  echo "usage: scripts/fuzz-readers.sh MINUTES [HARNESS...]" >&2
  exit 2
fi
minutes=$1
shift
seconds=$(awk -v m="$minutes" 'BEGIN { s = int(m * 60 + 0.5); if (s < 1 || m != m + 0) exit 1; print s }') || {
  echo "fuzz-readers: MINUTES must be a positive number, got '$minutes'" >&2
  exit 2
}
all=(psc_json off obj stl_ascii stl_binary ply_ascii ply_binary medit vtu msh mesh_tiny)
harnesses=("$@")
[ ${#harnesses[@]} -eq 0 ] && harnesses=("${all[@]}")
BUILD_DIR=${BUILD_DIR:-build-asan}
targets=()
for h in "${harnesses[@]}"; do
  [[ " ${all[*]} " == *" $h "* ]] || { echo "fuzz-readers: no harness '$h' (${all[*]})" >&2; exit 2; }
  targets+=("fuzz_$h")
done
bash scripts/build-sanitize.sh "$BUILD_DIR" --target "${targets[@]}"
source scripts/sanitizer/env.sh
out="$BUILD_DIR/fuzz"
mkdir -p "$out"

seed() {  # seed HARNESS: fills its corpus folder (libFuzzer keeps what it adds there)
  local h=$1 dir="$out/$1/corpus"
  mkdir -p "$dir" "$out/$1/findings"
  cp -n tests/fuzz_readers/seeds/"$h"/* "$dir"/ 2>/dev/null || true
  case $h in
    psc_json) cp -n tests/fixtures/generated/*.psc.json corpus/regression/*.psc.json "$dir"/ 2>/dev/null || true ;;
    off) find data/cgal/ -maxdepth 1 -name '*.off' -size -24k -exec cp -n {} "$dir"/ \; 2>/dev/null || true ;;
  esac
}

run() {  # run HARNESS: one libFuzzer run, its log in $out/NAME/log
  local h=$1 max_len=8192 timeout=30
  case $h in mesh_tiny) max_len=64 timeout=120 ;; vtu | medit | msh) max_len=16384 ;; esac
  seed "$h"
  local status=0
  nice -n 10 "$BUILD_DIR/tests/fuzz_readers/fuzz_$h" -seed="${FUZZ_SEED:-0}" -max_total_time="$seconds" -max_len=$max_len \
    -timeout=$timeout -report_slow_units=$timeout -rss_limit_mb=2560 -print_final_stats=1 -artifact_prefix="$out/$h/findings/" \
    "$out/$h/corpus" >"$out/$h/log" 2>&1 || status=$?
  echo "$status" >"$out/$h/status"
}

echo "fuzz-readers: ${#harnesses[@]} harnesses, $seconds s each, ${FUZZ_JOBS:-2} at once; logs in $out/NAME/log"
running=0
for h in "${harnesses[@]}"; do
  run "$h" &
  running=$((running + 1))
  if [ "$running" -ge "${FUZZ_JOBS:-2}" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true

found=0
printf '%-11s %12s %8s %8s %8s %7s  %s\n' harness executions cov ft exec/s corpus result
for h in "${harnesses[@]}"; do
  log="$out/$h/log"
  runs=$(awk '/^stat::number_of_executed_units:/ {n = $2} END {print n}' "$log")
  rate=$(awk '/^stat::average_exec_per_sec:/ {n = $2} END {print n}' "$log")
  last=$(grep -E '^#[0-9]+' "$log" | grep 'cov:' | tail -1)
  cov=$(sed -n 's/.*cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.*ft: \([0-9]*\).*/\1/p' <<<"$last")
  files=$(find "$out/$h/corpus" -type f | wc -l)
  result=ok
  # slow-unit-* files are libFuzzer's notes on slow inputs (under -timeout), not findings.
  if [ "$(cat "$out/$h/status")" != 0 ] || [ -n "$(ls -A "$out/$h/findings" | grep -v '^slow-unit-')" ]; then
    result="FINDING: $(ls "$out/$h/findings" | head -3 | tr '\n' ' ')(see $log)"
    found=1
  fi
  printf '%-11s %12s %8s %8s %8s %7s  %s\n' "$h" "${runs:-?}" "${cov:-?}" "${ft:-?}" "${rate:-?}" "$files" "$result"
done
if [ "$found" = 1 ]; then
  echo "fuzz-readers: findings above; replay one with $BUILD_DIR/tests/fuzz_readers/fuzz_NAME FILE," \
    "keep it in tests/fuzz_readers/findings/NAME/ and fix the reader" >&2
  exit 1
fi
