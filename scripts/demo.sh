#!/usr/bin/env bash
# README's run command: installs what is missing, builds, and runs the main
# job on the bundled default case (fandisk, from libcgal-demo's data set):
# import it, mesh it with DelPSC, verify the mesh, draw it, and end with the
# correctness report of the corpus's smoke cases.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh >/dev/null
BIN=${BUILD_DIR:-build}/cli/delpsc
OUT=out/demo
mkdir -p "$OUT"
CASE=data/cgal/fandisk.off

echo "== import $CASE"
"$BIN" import "$CASE" -o "$OUT/fandisk.psc.json"
echo "== mesh (DelPSC)"
"$BIN" mesh "$OUT/fandisk.psc.json" -o "$OUT/fandisk.vtu" --report "$OUT/fandisk.mesh-report.json" --quiet
"$BIN" info "$OUT/fandisk.vtu"
echo "== verify"
"$BIN" verify "$OUT/fandisk.psc.json" "$OUT/fandisk.vtu" --json "$OUT/fandisk.verify.json" || true
echo "== pictures"
xvfb-run -a "$BIN" render "$OUT/fandisk.vtu" -o "$OUT/fandisk-surface.png" || echo "(no picture: rendering failed)"
xvfb-run -a "$BIN" render "$OUT/fandisk.vtu" -o "$OUT/fandisk-cut.png" --cut || true
echo "== report of the smoke cases"
"$BIN" report --tags smoke -o "$OUT/report" || true
echo
echo "demo: outputs in $OUT/: fandisk.vtu (open it in ParaView), fandisk.verify.json,"
echo "      fandisk-surface.png, fandisk-cut.png, report/index.html"
