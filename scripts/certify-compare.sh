#!/usr/bin/env bash
# `delpsc mesh --certify` with --refine local against --refine halve on the
# inputs that need refinement: the certify regression cases (corpus/
# regression, property certify, from their lambda_rel) and the named corpus
# cases at a coarse lambda_rel. One line per case that did not certify at
# once: attempts, vertices and seconds of each mode; then the medians and
# the ratio of the totals, local/halve, over those cases.
# Usage: scripts/certify-compare.sh [BUILD_DIR] [CORPUS_LAMBDA_REL] [MAX_REFINEMENTS] [OUT_DIR]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN=${1:-$ROOT/build}/cli/delpsc
LAMBDA=${2:-0.25}
REFINEMENTS=${3:-5}
OUT=${4:-$(mktemp -d)}
mkdir -p "$OUT"
python3 - "$ROOT/corpus" > "$OUT/cases.txt" <<'PY'
import glob, json, os, sys
corpus = sys.argv[1]
for f in sorted(glob.glob(f"{corpus}/regression/*.case.json")):
    c = json.load(open(f))
    if c.get("property") == "certify" and c.get("status") == "fixed":
        print(os.path.basename(f)[:-10], c["options"]["lambda_rel"], "file", f[:-10] + ".psc.json")
PY
python3 "$ROOT/scripts/corpus-runs.py" --cases "$ROOT/corpus/manifest.json" "$ROOT/data/cgal" |
  sed "s/^\([^ ]*\) cad /\1 $LAMBDA file /; s/^\([^ ]*\) gen /\1 $LAMBDA gen /" >> "$OUT/cases.txt"
run() {  # name input lambda mode -> "attempts vertices seconds certified"
  local out=$OUT/$1.$4.vtu start rc
  start=$(date +%s.%N)
  set +e
  "$BIN" mesh "$2" -o "$out" --lambda-rel "$3" --certify --refine "$4" --max-refinements "$REFINEMENTS" --quiet 2>/dev/null
  rc=$?
  set -e
  python3 - "$out.certificate.json" "$(echo "$(date +%s.%N) - $start" | bc)" "$rc" <<'PY'
import json, sys
path, seconds, rc = sys.argv[1:4]
try:
    c = json.load(open(path))
    print(len(c["attempts"]), c["attempts"][-1]["vertices"], seconds, "yes" if c["certified"] else "no")
except (OSError, ValueError, KeyError):
    print(0, 0, seconds, f"exit{rc}")
PY
}
printf '%-52s %-14s %-14s %s\n' case 'local a/v/s' 'halve a/v/s' certified
: > "$OUT/ratios.txt"
while read -r name lam kind rest; do
  input=$rest
  if [ "$kind" = gen ]; then input=$OUT/$name.psc.json; "$BIN" generate $rest -o "$input" >/dev/null; fi
  read -r la lv ls lc < <(run "$name" "$input" "$lam" local)
  [ "$la" = 1 ] && continue  # certified at once: both modes are the same run
  read -r ha hv hs hc < <(run "$name" "$input" "$lam" halve)
  printf '%-52s %-14s %-14s %s/%s\n' "$name" "$la/$lv/$(printf %.1f "$ls")" "$ha/$hv/$(printf %.1f "$hs")" "$lc" "$hc"
  [ "$lc" = yes ] && [ "$hc" = yes ] && echo "$lv $hv $ls $hs" >> "$OUT/ratios.txt"
done < "$OUT/cases.txt"
python3 - "$OUT/ratios.txt" <<'PY'
import statistics, sys
rows = [list(map(float, l.split())) for l in open(sys.argv[1]) if l.strip()]
if rows:
    v = statistics.median(r[0] / r[1] for r in rows)
    t = statistics.median(r[2] / r[3] for r in rows)
    tv = sum(r[0] for r in rows) / sum(r[1] for r in rows)
    ts = sum(r[2] for r in rows) / sum(r[3] for r in rows)
    print(f"both certified on {len(rows)} cases: local/halve median vertices {v:.3f}, seconds {t:.3f}; "
          f"totals: vertices {tv:.3f}, seconds {ts:.3f}")
PY
