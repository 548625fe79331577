#!/usr/bin/env bash
# Protection on every named corpus run, two builds side by side (before,
# after): points, protecting balls, ball refinements (every shrink of a
# ball, at placement or asked for by Mesh2Complex) and rebuilds (the
# triangulation rebuilt after a ball refinement during Mesh2Complex, the
# costly kind), and the mesher's seconds; the totals at the end.
# Usage: scripts/protection-corpus.sh BEFORE_BUILD AFTER_BUILD [OUT_DIR] [CASE,CASE...|regression]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BEFORE=$1/cli/delpsc
AFTER=$2/cli/delpsc
OUT=${3:-$(mktemp -d)}
mkdir -p "$OUT"
python3 "$ROOT/scripts/corpus-runs.py" "$ROOT/corpus/manifest.json" "$ROOT/data/cgal" "${4:-}" > "$OUT/runs.txt"
figures() {  # report.json -> "points balls refinements rebuilds seconds status"
  python3 - "$1" <<'PY'
import json, sys
try:
    r = json.load(open(sys.argv[1]))
    i = r["inserted"]
    print(r["counts"]["points"], i["protecting_balls"], i["ball_refinements"], i["rebuilds"],
          f"{r['seconds']['total']:.2f}", r["status"])
except (OSError, ValueError, KeyError):
    print("- - - - - none")
PY
}
printf '%-48s %-7s | %-36s | %-36s\n' case params 'before: points balls refine rebuild s' 'after: points balls refine rebuild s'
: > "$OUT/totals.txt"
while read -r name pname lrel rho limit kind rest; do
  input=$OUT/$name.psc.json
  if [ "$kind" = cad ] || [ "$kind" = file ]; then input=$rest; elif [ ! -f "$input" ]; then "$BEFORE" generate $rest -o "$input" >/dev/null; fi
  cols=()
  for side in before after; do
    bin=$BEFORE; [ $side = after ] && bin=$AFTER
    set +e
    "$bin" mesh "$input" -o "$OUT/$name-$pname.$side.vtu" --lambda-rel "$lrel" --rho "$rho" --time-limit "$limit" \
      --quiet --report "$OUT/$name-$pname.$side.json" 2>/dev/null
    set -e
    cols+=("$(figures "$OUT/$name-$pname.$side.json")")
  done
  printf '%-48s %-7s | %-36s | %-36s\n' "$name" "$pname" "${cols[0]}" "${cols[1]}"
  echo "${cols[0]} ${cols[1]}" >> "$OUT/totals.txt"
done < "$OUT/runs.txt"
awk '$1 != "-" && $7 != "-" {for (i = 1; i <= 5; ++i) { b[i] += $i; a[i] += $(i + 6) } ++n}
  END {printf "totals over %d runs, before -> after: points %d -> %d, balls %d -> %d, ball refinements %d -> %d, rebuilds %d -> %d, seconds %.1f -> %.1f\n",
       n, b[1], a[1], b[2], a[2], b[3], a[3], b[4], a[4], b[5], a[5]}' "$OUT/totals.txt"
echo "files in $OUT"
