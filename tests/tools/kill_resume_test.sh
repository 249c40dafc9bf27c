#!/usr/bin/env bash
# Kills `ruda run` with SIGKILL after its first checkpoint, resumes it, and checks that the final
# archive and scores are byte-identical to an uninterrupted run's: kill_resume_test.sh RUDA
# [ENGINE] (mujoco by default; dart runs 16 iterations of 8, since it simulates ~3x slower).
set -euo pipefail
ruda=$1
engine=${2:-mujoco}
iterations=40 batch=16
[ "$engine" = dart ] && iterations=16 batch=8
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/config.json" <<JSON
{"task": "forward", "variant": "ruda", "iterations": $iterations, "batch_size": $batch,
 "target_size": 60, "encoder_max_epochs": 2, "encoder_first_gap": 3, "task_period": 5,
 "refill_period": 4, "checkpoint_iterations": 3, "seed": 3, "threads": 2, "engine": "$engine"}
JSON

"$ruda" run --config "$work/config.json" --out "$work/whole" > /dev/null 2>&1

"$ruda" run --config "$work/config.json" --out "$work/killed" > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  [ -f "$work/killed/checkpoint.bin" ] && break
  sleep 0.05
done
sleep 0.3
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
if [ -f "$work/killed/summary.json" ]; then
  echo "the run finished before it could be killed: make it longer"
  exit 1
fi
rows_before=$(wc -l < "$work/killed/progress.csv")

"$ruda" run --resume "$work/killed" --threads 1 > "$work/resume.log" 2>&1 || { cat "$work/resume.log"; exit 1; }

for f in genomes.npy descriptors.npy fitness.npy final_pose.npy duty_factor.npy ids.npy \
         in_buffer.npy observations.npy buffer_descriptors.npy archive.csv; do
  cmp "$work/whole/archive/$f" "$work/killed/archive/$f"
done
for key in task_score container_score archive_size evaluations threshold; do
  a=$(grep "\"$key\"" "$work/whole/summary.json")
  b=$(grep "\"$key\"" "$work/killed/summary.json")
  [ "$a" = "$b" ] || { echo "summary differs on $key: $a vs $b"; exit 1; }
done
grep -q "\"engine\": \"$engine\"" "$work/killed/summary.json" ||
  { echo "summary.json does not say engine $engine"; exit 1; }
rows=$(wc -l < "$work/killed/progress.csv")
[ "$rows" -eq $((iterations + 1)) ] ||
  { echo "progress.csv has $rows lines, expected $((iterations + 1))"; exit 1; }
echo "$engine: killed with $rows_before progress lines written; resumed on 1 thread; identical results"
