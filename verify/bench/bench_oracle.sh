#!/usr/bin/env bash
# tbp against the independent oracle on every corpus case and parameter set
# whose DelPSC mesh has at most 5000 vertices (test_oracle_corpus, all
# parameter sets, not only the coarsest ctest runs), then the totals: runs
# compared and skipped, (simplex, element) pairs compared and agreed, pairs
# the oracle left undecided, and the oracle's and tbp's seconds.
# Usage: verify/bench/bench_oracle.sh [BUILD_DIR] [GTEST_FILTER]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${1:-$ROOT/build}
FILTER=${2:-*}
LOG=$(mktemp)
trap 'rm -f "$LOG"' EXIT
"$BUILD/tests/corpus/test_oracle_corpus" --gtest_filter="$FILTER" > "$LOG" || true
grep -E '^oracle-corpus |^\[  FAILED  \].*ms\)$' "$LOG" || true
awk '
  /^oracle-corpus / {
    for (i = 2; i <= NF; ++i) { split($i, kv, "="); v[kv[1]] = kv[2] }
    runs++; cmp += v["compared"]; agr += v["agreed"]; dis += v["disagreed"]; und += v["undecided"]
    md += v["mesh_disagreed"]; os += v["oracle_s"]; ts += v["tbp_s"]; simp += v["delaunay_simplices"]
  }
  /^\[  SKIPPED \].*ms\)$/ { skipped++ }
  END {
    printf "runs compared %d, skipped (above 5000 vertices) %d\n", runs, skipped
    printf "Delaunay simplices judged %d; (simplex, element) pairs compared %d, agreed %d, disagreed %d\n", simp, cmp, agr, dis
    printf "pairs the oracle left undecided %d; disagreements with the mesh itself %d\n", und, md
    printf "oracle %.1f s, tbp (restricted_delaunay_complex) %.1f s\n", os, ts
  }' "$LOG"
