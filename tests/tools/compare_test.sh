#!/usr/bin/env bash
# ruda compare on 5 random controllers at two timesteps writes every file it names, with one
# row per controller and passing reference cases (the tripod gait among them).
set -euo pipefail
ruda=$1
out=$2
rm -rf "$out"
"$ruda" compare --random 5 --seed 3 --threads 2 --timestep 0.005 --timestep 0.002 --out "$out" > "$out.log"
for f in compare.json compare.md distributions.csv speed.csv reference.csv \
         controllers-dt0.005.csv controllers-dt0.002.csv \
         final-positions-dt0.005.png final-distance-dt0.005.png \
         final-positions-dt0.002.png final-distance-dt0.002.png; do
  [ -s "$out/$f" ] || { echo "missing or empty: $f"; exit 1; }
done
# a header and five rows per timestep; PNG signatures; no temporary files left
[ "$(wc -l < "$out/controllers-dt0.005.csv")" -eq 6 ] || { echo "controllers csv rows"; exit 1; }
for p in "$out"/*.png; do
  [ "$(head -c 4 "$p" | tail -c 3)" = "PNG" ] || { echo "not a PNG: $p"; exit 1; }
done
if ls -A "$out" | grep -q -E 'partial|\.gp|\.tmp-'; then echo "temporary files left"; exit 1; fi
grep -q '"passes": true' "$out/compare.json"
# the five known-answer cases at each timestep, the tripod gait among them (it walks alike on both)
[ "$(grep -c '"name": "tripod gait"' "$out/compare.json")" -eq 2 ] || { echo "no tripod gait case"; exit 1; }
if grep -q '"passes": false' "$out/compare.json"; then echo "a reference case failed"; exit 1; fi
grep -q "MuJoCo/DART" "$out.log"
# a path is data, never code: a backquoted --out runs no command and gets its plots
hostile="$out-odd \`touch $out-MARK\` \$(touch $out-MARK)"
rm -rf "$hostile" "$out-MARK"
"$ruda" compare --random 2 --seed 3 --threads 2 --out "$hostile" > "$out.hostile.log"
if [ -e "$out-MARK" ]; then echo "a command in --out ran"; exit 1; fi
[ "$(head -c 4 "$hostile/final-positions-dt0.005.png" | tail -c 3)" = "PNG" ] || { echo "no plot under a hostile --out"; exit 1; }
rm -rf "$hostile"
echo "compare outputs complete"
