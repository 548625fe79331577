#!/usr/bin/env bash
# Times each check of `delpsc verify` on a DelPSC mesh of about 100k
# tetrahedra (fandisk at lambda-rel 0.006 gives about 85k) and prints the
# ratio of the whole verification to the mesher's time (target: below 2).
# Usage: verify/bench/bench_verify.sh [BUILD_DIR] [LAMBDA_REL] [MODEL.off]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${1:-$ROOT/build}
LAMBDA=${2:-0.006}
MODEL=${3:-$ROOT/data/cgal/fandisk.off}
BIN=$BUILD/cli/delpsc
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
"$BIN" import "$MODEL" -o "$OUT/in.psc.json" >/dev/null
t0=$(date +%s.%N)
"$BIN" mesh "$OUT/in.psc.json" -o "$OUT/mesh.vtu" --lambda-rel "$LAMBDA" | head -1
t1=$(date +%s.%N)
"$BIN" verify "$OUT/in.psc.json" "$OUT/mesh.vtu" --json "$OUT/verify.json" >/dev/null || true
t2=$(date +%s.%N)
python3 - "$OUT/verify.json" "$t0" "$t1" "$t2" <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
t0, t1, t2 = map(float, sys.argv[2:5])
print(f"{'check':10} {'status':7} {'seconds':>8}")
print(f"{'setup':10} {'':7} {report['setup_seconds']:8.2f}")
for c in report["checks"]:
    print(f"{c['name']:10} {c['status']:7} {c['seconds']:8.2f}")
mesh, verify = t1 - t0, t2 - t1
print(f"mesher {mesh:.2f} s, verify (whole command, reading included) {verify:.2f} s, ratio {verify / mesh:.2f}")
PY
