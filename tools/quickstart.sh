#!/usr/bin/env bash
# Sets everything up on a fresh Debian bookworm machine, builds, and runs a small real
# experiment: RUDA on the moving-forward task for 100 iterations (about two minutes on 2 cores),
# then renders its best behaviour to video and writes the explorer's page of the run. Prints
# where its results are, the explorer page last.
set -euo pipefail
cd "$(dirname "$0")/.."

tools/setup.sh --quickstart

out="results/quickstart-$(date +%Y%m%d-%H%M%S)"
echo "quickstart: RUDA on moving forward, 100 iterations of 128 evaluations"
build/ruda run --task forward --variant ruda --iterations 100 --seed 1 --out "$out"
echo "quickstart: rendering the best behaviour (headless, OSMesa)"
build/ruda render --run "$out" --select best
echo "quickstart: results in $out (summary.json, progress.csv, archive/*.npy, archive/archive.csv)"
echo "quickstart: video and poster in $out/videos"
echo "quickstart: writing the explorer (the archive as a scatter, curves, the best elites' videos)"
build/ruda explore "$out" --videos 3
echo "quickstart: open $out/explorer/index.html in a browser (from disk, no server needed)"
