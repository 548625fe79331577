#!/usr/bin/env bash
# `delpsc mesh --certify` on every named corpus case (not the regression
# cases): one line per case with the attempts, the lambda reached, vertices,
# seconds and the verdict; the count certified at the end.
# Usage: scripts/certify-corpus.sh [BUILD_DIR] [LAMBDA_REL] [MAX_REFINEMENTS] [OUT_DIR]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN=${1:-$ROOT/build}/cli/delpsc
LAMBDA=${2:-0.08}
REFINEMENTS=${3:-3}
OUT=${4:-$(mktemp -d)}
mkdir -p "$OUT"
python3 "$ROOT/scripts/corpus-runs.py" --cases "$ROOT/corpus/manifest.json" "$ROOT/data/cgal" > "$OUT/cases.txt"
certified=0 total=0
printf '%-20s %-10s %9s %9s %8s  %s\n' case attempts lambda vertices seconds verdict
while read -r name kind rest; do
  input=$OUT/$name.psc.json
  if [ "$kind" = cad ]; then input=$rest; else "$BIN" generate $rest -o "$input" >/dev/null; fi
  start=$(date +%s.%N)
  set +e
  "$BIN" mesh "$input" -o "$OUT/$name.vtu" --lambda-rel "$LAMBDA" --certify --max-refinements "$REFINEMENTS" \
    --quiet 2>"$OUT/$name.err"
  rc=$?
  set -e
  seconds=$(echo "$(date +%s.%N) - $start" | bc)
  total=$((total + 1))
  [ $rc -eq 0 ] && certified=$((certified + 1))
  python3 - "$OUT/$name.vtu.certificate.json" "$name" "$seconds" "$rc" <<'PY'
import json, sys
path, name, seconds, rc = sys.argv[1:5]
try:
    c = json.load(open(path))
    a = c["attempts"][-1]
    print(f"{name:20} {len(c['attempts']):<10} {a['lambda']:9.4g} {a['vertices']:9} {float(seconds):8.1f}  "
          f"{'certified' if c['certified'] else 'not certified: ' + a['verdict']}")
except (OSError, ValueError, KeyError):
    print(f"{name:20} {'-':<10} {'-':>9} {'-':>9} {float(seconds):8.1f}  exit {rc} (no certificate)")
PY
done < "$OUT/cases.txt"
echo "certified $certified of $total (lambda_rel $LAMBDA, at most $REFINEMENTS refinements); files in $OUT"
