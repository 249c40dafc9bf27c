#!/usr/bin/env bash
# Sets everything up on a fresh Debian bookworm machine, builds, and runs a first batch of
# evaluations: 256 random controllers on the hexapod. Prints where the results are.
set -euo pipefail
cd "$(dirname "$0")/.."

tools/setup.sh

out="results/quickstart-$(date +%Y%m%d-%H%M%S)"
mkdir -p "$out"
echo "quickstart: evaluating 256 random controllers on the hexapod"
build/ruda eval --random 256 --seed 1 --out "$out/eval.json" | tee "$out/summary.json"
echo "quickstart: results in $out (eval.json: every evaluation; summary.json: the totals)"
