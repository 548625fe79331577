#!/usr/bin/env bash
# The performance target of issue 11: `delpsc verify` (all checks) at most 1x
# the mesher's time and at most 2x its peak memory, on fandisk at lambda_rel
# 0.0025 (about 143k vertices). Meshes REPEATS times and verifies each mesh,
# each command under /usr/bin/time (wall, user+sys CPU, peak RSS), and prints
# the per-check seconds of the last verify, the medians and both ratios.
# CPU seconds are printed too: on a machine shared with builds the wall
# clock measures the load more than the code.
# Usage: verify/bench/bench_verify.sh [BUILD_DIR] [LAMBDA_REL] [MODEL.off] [REPEATS]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${1:-$ROOT/build}
LAMBDA=${2:-0.0025}
MODEL=${3:-$ROOT/data/cgal/fandisk.off}
REPEATS=${4:-1}
BIN=$BUILD/cli/delpsc
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
"$BIN" import "$MODEL" -o "$OUT/in.psc.json" >/dev/null
# One line per run: wall seconds, CPU seconds, peak RSS in KB.
timed() {
  local log=$1
  shift
  /usr/bin/time -f "%e %U %S %M" -o "$OUT/time" "$@" >/dev/null 2>&1 || true
  awk '{ printf "%s %.2f %s\n", $1, $2 + $3, $4 }' "$OUT/time" >>"$log"
}
for i in $(seq "$REPEATS"); do
  timed "$OUT/mesh.log" "$BIN" mesh "$OUT/in.psc.json" -o "$OUT/mesh.vtu" --lambda-rel "$LAMBDA"
  timed "$OUT/verify.log" "$BIN" verify "$OUT/in.psc.json" "$OUT/mesh.vtu" --json "$OUT/verify.json"
done
python3 - "$OUT/verify.json" "$OUT/mesh.log" "$OUT/verify.log" <<'PY'
import json, statistics, sys
report = json.load(open(sys.argv[1]))
print(f"{'check':10} {'status':9} {'seconds':>8}")
print(f"{'setup':10} {'':9} {report['setup_seconds']:8.2f}")
for c in report["checks"]:
    print(f"{c['name']:10} {c['status']:9} {c['seconds']:8.2f}")
def medians(path):
    rows = [list(map(float, line.split())) for line in open(path)]
    return [statistics.median(col) for col in zip(*rows)], len(rows)
(mw, mc, mm), n = medians(sys.argv[2])
(vw, vc, vm), _ = medians(sys.argv[3])
print(f"medians of {n} run(s)")
print(f"mesher: {mw:.2f} s wall, {mc:.2f} s CPU, {mm / 1024:.1f} MB peak")
print(f"verify: {vw:.2f} s wall, {vc:.2f} s CPU, {vm / 1024:.1f} MB peak (whole command, reading included)")
print(f"ratio verify/mesher: time {vw / mw:.2f} (wall), {vc / mc:.2f} (CPU); memory {vm / mm:.2f} "
      f"(targets: time 1, memory 2)")
PY
