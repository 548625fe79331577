#!/usr/bin/env bash
# README's run command: installs what is missing, builds, and runs the main
# job on the bundled default case (fandisk, from libcgal-demo's data set).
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
echo "== info"
"$BIN" info "$OUT/fandisk.psc.json"
echo
echo "demo: outputs in $OUT/"
