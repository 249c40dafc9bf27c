#!/usr/bin/env bash
# Every variant's QD loop on the DART backend: `ruda run --engine dart` finishes, config.json and
# summary.json name the engine, and one seed gives the same archive on 1 and 2 threads.
set -euo pipefail
ruda=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo '{"batch_size": 8, "target_size": 30, "task_period": 2, "encoder_max_epochs": 2}' \
  > "$work/small.json"
for task_variant in forward:ruda forward:aurora halfroll:rmes halfroll:mes navigation:hc; do
  task=${task_variant%%:*} variant=${task_variant##*:}
  out="$work/$task-$variant"
  "$ruda" run --engine dart --task "$task" --variant "$variant" --seed 5 --iterations 3 \
    --threads 2 --config "$work/small.json" --out "$out" > "$out.log" 2>&1 ||
    { cat "$out.log"; exit 1; }
  for f in config.json summary.json; do
    grep -q '"engine": "dart"' "$out/$f" || { echo "$out/$f does not say engine dart"; exit 1; }
  done
  grep -q '"invalid_evaluations": 0' "$out/summary.json" ||
    { echo "$task/$variant: invalid evaluations on DART"; grep invalid "$out/summary.json"; exit 1; }
done
# thread count never changes results, on DART as on MuJoCo
"$ruda" run --engine dart --task forward --variant ruda --seed 5 --iterations 3 --threads 1 \
  --config "$work/small.json" --out "$work/one-thread" > /dev/null 2>&1
for f in genomes.npy descriptors.npy final_pose.npy archive.csv; do
  cmp "$work/forward-ruda/archive/$f" "$work/one-thread/archive/$f"
done
# and DART is not MuJoCo: the same seed's first evaluations end elsewhere
"$ruda" run --task forward --variant ruda --seed 5 --iterations 3 --threads 2 \
  --config "$work/small.json" --out "$work/mujoco" > /dev/null 2>&1
if cmp -s "$work/forward-ruda/archive/final_pose.npy" "$work/mujoco/archive/final_pose.npy"; then
  echo "the DART run's final poses equal MuJoCo's: the engine was not used"
  exit 1
fi
echo "every variant ran on DART; 1 and 2 threads identical; differs from MuJoCo"
