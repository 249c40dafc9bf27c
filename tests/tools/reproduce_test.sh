#!/usr/bin/env bash
# ruda reproduce on a small grid: claims.json and reproduction.md are written, their p-values
# agree with an independent Mann-Whitney computation (check_claims.py), a second call resumes
# (nothing to run) and writes the same claims, and a malformed claims file is refused before any
# run starts. reproduce_test.sh RUDA WORK
set -euo pipefail
ruda=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
echo '{"batch_size": 8, "target_size": 30, "task_period": 1, "encoder_max_epochs": 2}' \
  > "$work/small.json"
out="$work/repro"
args=(--tasks forward,halfroll --variants ruda,rmes,aurora,mes --seeds 1,2,3 --iterations 2
      --config "$work/small.json" --jobs 2 --out "$out")
"$ruda" reproduce "${args[@]}" > "$work/first.log" 2>&1 || { cat "$work/first.log"; exit 1; }
grep -q "24 runs, 12 claims" "$work/first.log" || { cat "$work/first.log"; exit 1; }
for f in claims.json reproduction.md analysis/report.md analysis/final.csv; do
  [ -s "$out/$f" ] || { echo "missing $out/$f"; exit 1; }
done
grep -q "^| C1 | " "$out/reproduction.md" || { echo "reproduction.md has no C1 row"; exit 1; }
grep -q "the paper.s evaluations would take" "$out/reproduction.md" ||
  { echo "reproduction.md does not project the paper's scale"; exit 1; }
grep -q "ruda reproduce --tasks forward,halfroll" "$out/reproduction.md" ||
  { echo "reproduction.md does not say how to repeat it"; exit 1; }
# navigation and hc were not run: their claims are not tested, and say so
python3 - "$out/claims.json" <<'PY'
import json, sys
claims = {c["id"]: c for c in json.load(open(sys.argv[1]))}
assert claims["C4"]["status"] == "not tested", claims["C4"]["status"]
assert "navigation/ruda" in claims["C4"]["missing"]
# C2 compares with hc too: tested on the pairs without it, and said to be incomplete
assert claims["C2"]["status"] != "not tested" and not claims["C2"]["complete"]
assert claims["C2"]["missing"] == ["forward/hc"], claims["C2"]["missing"]
assert all(p["lesser"] != "hc" for p in claims["C2"]["pairs"])
assert claims["C1"]["status"] != "not tested" and claims["C1"]["complete"]
assert all("median" in g for g in claims["C1"]["groups"])
PY
python3 "$here/check_claims.py" "$out"

# resumed: every run is finished, the claims come out the same
cp "$out/claims.json" "$work/claims-first.json"
"$ruda" reproduce "${args[@]}" > "$work/second.log" 2>&1 || { cat "$work/second.log"; exit 1; }
grep -q "24 runs, 0 to do" "$work/second.log" || { cat "$work/second.log"; exit 1; }
cmp "$out/claims.json" "$work/claims-first.json"

# a path is data: a reproduction whose --out carries backquotes and $() runs no command
hostile="$work/repro \`touch $work/MARK1\` \$(touch $work/MARK2)"
"$ruda" reproduce --tasks forward --variants ruda,rmes --seeds 1,2 --iterations 1 \
  --config "$work/small.json" --jobs 2 --out "$hostile" > "$work/hostile.log" 2>&1 ||
  { cat "$work/hostile.log"; exit 1; }
if [ -e "$work/MARK1" ] || [ -e "$work/MARK2" ]; then echo "a command in --out ran"; exit 1; fi
[ -s "$hostile/reproduction.md" ] && [ -s "$hostile/analysis/report.md" ] ||
  { echo "no reproduction under a hostile --out"; exit 1; }

# a malformed claims file: one line, before any run
echo '{"claims": [{"id": "X"}]}' > "$work/bad-claims.json"
if "$ruda" reproduce --tasks forward --variants ruda --seeds 9 --iterations 1 \
    --claims "$work/bad-claims.json" --out "$work/never" > "$work/bad.log" 2>&1; then
  echo "a malformed claims file was accepted"; exit 1
fi
grep -q "ruda: error: .*bad-claims.json: claim X: 'text' is missing" "$work/bad.log" ||
  { cat "$work/bad.log"; exit 1; }
[ ! -e "$work/never/runs/forward-ruda-s9" ] || { echo "a run started despite the bad claims"; exit 1; }
echo "reproduce: claims written, p-values agree, resumed identically, bad claims refused"
