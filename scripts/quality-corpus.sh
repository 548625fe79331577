#!/usr/bin/env bash
# Tetrahedron quality of every named corpus case (not the regression cases)
# at each of its manifest parameter sets: one line per run with the
# vertices, the smallest dihedral angle, the share of tetrahedra below 1
# degree, and the mesher's seconds; the runs below 1 degree at the end.
# Surface-only runs have no tetrahedra and are left out.
# Usage: scripts/quality-corpus.sh [BUILD_DIR] [OUT_DIR] [CASE,CASE...]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN=${1:-$ROOT/build}/cli/delpsc
OUT=${2:-$(mktemp -d)}
ONLY=${3:-}
mkdir -p "$OUT"
python3 "$ROOT/scripts/corpus-runs.py" "$ROOT/corpus/manifest.json" "$ROOT/data/cgal" "$ONLY" > "$OUT/runs.txt"
printf '%-20s %-7s %9s %9s %8s %8s\n' case params vertices mindih '<1deg %' seconds
below=()
while read -r name pname lrel rho limit kind rest; do
  input=$OUT/$name.psc.json
  if [ "$kind" = cad ]; then input=$rest; elif [ ! -f "$input" ]; then "$BIN" generate $rest -o "$input" >/dev/null; fi
  mesh=$OUT/$name-$pname.vtu
  set +e
  "$BIN" mesh "$input" -o "$mesh" --lambda-rel "$lrel" --rho "$rho" --time-limit "$limit" --quiet \
    --report "$OUT/$name-$pname.report.json" 2>"$OUT/$name-$pname.err"
  "$BIN" verify "$input" "$mesh" --checks quality --json "$OUT/$name-$pname.quality.json" >/dev/null 2>&1
  set -e
  line=$(python3 - "$OUT/$name-$pname.report.json" "$OUT/$name-$pname.quality.json" "$name" "$pname" <<'PY'
import json, sys
rep, qual, name, pname = sys.argv[1:5]
try:
    r = json.load(open(rep))
    q = json.load(open(qual))
    check = next(c for c in q["checks"] if c["name"] == "quality")
    f = check["figures"]
    counts = check["details"]["tet_min_dihedral_deg"]["histogram"]["counts"]  # one-degree bins from 0
    tets = max(1, sum(counts))
    print(f"{name:20} {pname:7} {r['counts']['points']:9} {f['min_dihedral_deg']:9.3f} "
          f"{100.0 * counts[0] / tets:8.3f} {r['seconds']['total']:8.1f}")
except (OSError, ValueError, KeyError, StopIteration) as e:
    print(f"{name:20} {pname:7} {'-':>9} {'-':>9} {'-':>8} {'-':>8}  no figures ({type(e).__name__} {e})")
PY
)
  echo "$line"
  mindih=$(echo "$line" | awk '{print $4}')
  if [ "$mindih" != - ] && awk -v x="$mindih" 'BEGIN{exit !(x < 1)}'; then below+=("$name/$pname"); fi
done < "$OUT/runs.txt"
echo "runs below 1 degree: ${#below[@]}${below:+ (${below[*]})}; files in $OUT"
