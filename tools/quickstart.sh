#!/usr/bin/env bash
# Sets everything up on a fresh Debian bookworm machine, builds, and runs a small real
# experiment: RUDA on the moving-forward task for 100 iterations (about two minutes on 2 cores).
# Prints where its results are.
set -euo pipefail
cd "$(dirname "$0")/.."

tools/setup.sh

out="results/quickstart-$(date +%Y%m%d-%H%M%S)"
echo "quickstart: RUDA on moving forward, 100 iterations of 128 evaluations"
build/ruda run --task forward --variant ruda --iterations 100 --seed 1 --out "$out"
echo "quickstart: results in $out (summary.json, progress.csv, archive/*.npy, archive/archive.csv)"
