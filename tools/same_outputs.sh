#!/usr/bin/env bash
# Whether two ruda binaries give the same outputs, byte for byte: the same small eval, runs of
# every variant on every task, comparisons with DART, a sweep and an analysis from each, then
# every file compared. Timings (rates, seconds), logs, checkpoints (they hold wall times), each
# tree's own path and the build's description are left out; everything else must match.
# For refactoring: build the old and the new tree with the same flags, then
#   tools/same_outputs.sh OLD/build/ruda NEW/build/ruda [SCRATCH]
# prints each file that differs and exits 1 if any does. B_CONFIG='{"key": value, ...}' adds keys
# to the runs' configuration for B only (a new key that restores an earlier behaviour); B's
# config.json files then differ by those keys.
set -euo pipefail
if [ $# -lt 2 ]; then echo "usage: $0 RUDA_A RUDA_B [SCRATCH]" >&2; exit 2; fi
a_bin=$(realpath "$1"); b_bin=$(realpath "$2")
scratch=${3:-${TMPDIR:-/tmp}/ruda-same-outputs}
model=$(cd "$(dirname "$0")/.." && pwd)/models/hexapod.xml

outputs() {  # BINARY FOLDER [EXTRA_CONFIG]
  local ruda=$1 out=$2 extra=${3:-}
  [ -n "$extra" ] || extra='{}'
  rm -rf "$out"; mkdir -p "$out"
  echo '{"batch_size": 16, "target_size": 40, "task_period": 2, "encoder_max_epochs": 3, "refill_period": 3}' |
    jq -c --argjson extra "$extra" '. + $extra' > "$out/small.json"
  "$ruda" eval --random 12 --seed 3 --threads 2 --model "$model" > "$out/eval.json"
  for v in ruda aurora rmes mes hc; do
    "$ruda" run --task forward --variant $v --iterations 6 --seed 1 --threads 2 --model "$model" \
      --config "$out/small.json" --out "$out/run-$v" > "$out/run-$v.log" 2>&1
  done
  "$ruda" run --task navigation --variant ruda --iterations 5 --seed 2 --threads 2 --model "$model" \
    --config "$out/small.json" --out "$out/run-nav" > "$out/run-nav.log" 2>&1
  "$ruda" run --task halfroll --variant rmes --iterations 5 --seed 2 --threads 2 --model "$model" \
    --config "$out/small.json" --out "$out/run-hr" > "$out/run-hr.log" 2>&1
  # a build without DART refuses: its outputs then lack the comparisons, which shows
  "$ruda" compare --random 12 --seed 11 --threads 2 --model "$model" --out "$out/compare" \
    > "$out/compare.log" 2>&1 || rm -rf "$out/compare"
  "$ruda" compare --run "$out/run-ruda" --select top:4 --threads 2 --out "$out/compare-run" \
    > "$out/compare-run.log" 2>&1 || rm -rf "$out/compare-run"
  "$ruda" sweep --tasks forward halfroll --variants ruda hc --seeds 1 2 --iterations 4 --jobs 2 \
    --config "$out/small.json" --out "$out/sweep" > "$out/sweep.log" 2>&1
  "$ruda" analyze "$out"/run-{ruda,aurora,rmes,mes,hc} --out "$out/analysis" > "$out/analyze.log" 2>&1
}

# a file as compared: timings, the tree's path and the build's description taken out
normalised() {  # FILE ROOT
  case "$1" in
    *.log | */logs/* | */speed.csv | */checkpoint.bin) return 1 ;;
    *.json) jq -S 'walk(if type == "object" then with_entries(select(.key |
                 test("(_per_s|_s|seconds|mujoco_over_dart|build)$") | not)) else . end)' "$1" |
              sed "s|$2|ROOT|g" ;;
    */progress.csv) cut -d, -f1-22,28- "$1" ;;  # 23-27 are rates and seconds
    *.md) grep -v -- "- speed:" "$1" | sed "s|$2|ROOT|g" ;;
    *) sed "s|$2|ROOT|g" "$1" ;;
  esac
}

echo "outputs of $a_bin ..."; outputs "$a_bin" "$scratch/a"
echo "outputs of $b_bin ..."; outputs "$b_bin" "$scratch/b" "${B_CONFIG:-}"
status=0 compared=0
while IFS= read -r f; do
  if [ ! -e "$scratch/b/$f" ]; then echo "only from A: $f"; status=1; continue; fi
  if normalised "$scratch/a/$f" "$scratch/a" > "$scratch/x" 2>/dev/null; then
    normalised "$scratch/b/$f" "$scratch/b" > "$scratch/y"
    cmp -s "$scratch/x" "$scratch/y" || { echo "differs: $f"; status=1; }
    compared=$((compared + 1))
  fi
done < <(cd "$scratch/a" && find . -type f | sort)
while IFS= read -r f; do
  [ -e "$scratch/a/$f" ] || { echo "only from B: $f"; status=1; }
done < <(cd "$scratch/b" && find . -type f | sort)
echo "$compared files compared: $([ $status = 0 ] && echo "all the same" || echo "some differ")"
exit $status
