#!/usr/bin/env bash
# A change meant to keep the mesher's output (a speed-up, a tidy) is checked
# on a fixed set: the CAD models, generated wedge, fin and metaball, and a
# 1-degree wedge, each meshed once; prints each run's seconds and peak memory
# and the md5 of each mesh. Run it with the binary before and after the
# change and compare the md5 lines.
# Usage: scripts/identity-set.sh BUILD_DIR OUT_DIR
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN=${1:?usage: identity-set.sh BUILD_DIR OUT_DIR}/cli/delpsc
OUT=${2:?usage: identity-set.sh BUILD_DIR OUT_DIR}
CAD=$ROOT/data/cgal
mkdir -p "$OUT"
"$BIN" generate wedge --seed 1 -o "$OUT/wedge.psc.json" >/dev/null
"$BIN" generate fin --seed 1 -o "$OUT/fin.psc.json" >/dev/null
"$BIN" generate metaball --seed 1 -o "$OUT/metaball.psc.json" >/dev/null
"$BIN" generate wedge --seed 1 --set angle_deg=1 --set flap=0 -o "$OUT/wedge-1deg.psc.json" >/dev/null
run() {
  local name=$1 input=$2 lambda_rel=$3
  /usr/bin/time -f "$name %e s %M KB" "$BIN" mesh "$input" --lambda-rel "$lambda_rel" -o "$OUT/$name.vtu" \
    --report "$OUT/$name.json" --quiet
}
run fandisk "$CAD/fandisk.off" 0.005
run anchor "$CAD/anchor.off" 0.01
run part "$CAD/part.off" 0.015
run rotor "$CAD/rotor_small.off" 0.03
run wedge "$OUT/wedge.psc.json" 0.03
run fin "$OUT/fin.psc.json" 0.03
run metaball "$OUT/metaball.psc.json" 0.03
run wedge-1deg "$OUT/wedge-1deg.psc.json" 0.08
(cd "$OUT" && md5sum ./*.vtu)
