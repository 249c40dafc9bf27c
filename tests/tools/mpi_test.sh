#!/usr/bin/env bash
# ruda under mpirun on one machine (oversubscribed): usage mpi_test.sh RUDA equal|faults|sweep
#   equal   3 ranks give the local run's results, byte for byte; commands that do not use MPI
#           refuse under it; bench --mpi on 1-step episodes (where rank 0 queues many genomes per
#           worker and workers gather many results per message) gives the local results too, and
#           reports rank 0's CPU per evaluation and the ceiling it implies
#   faults  a worker killed mid-run ends the job within a bounded time, naming the rank, and
#           --resume with 2 ranks finishes identically; a stopped (unresponsive) worker is found
#           by --mpi-timeout, named, and --resume without MPI finishes identically
#   sweep   ruda sweep under 3 ranks gives the local sweep's runs
set -euo pipefail
ruda=$1
mode=$2
work=$(mktemp -d)
cleanup() {
  # nothing of a failed test may be left running
  [ -n "${job:-}" ] && kill -9 "$job" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
# under AddressSanitizer: OpenMPI unloads its components in MPI_Finalize and leaves allocations
# that LeakSanitizer can neither attribute nor suppress, so leak checking is off for the ranks
# (every other check stays on; our own code's leaks are checked by the unit suites)
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0"
mpi=(mpirun --oversubscribe --bind-to none)
[ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)

same_results() {  # run folder A, run folder B
  [ "$(ls "$1/archive")" = "$(ls "$2/archive")" ] || { echo "archive files differ"; exit 1; }
  for f in "$1"/archive/*; do
    cmp "$f" "$2/archive/$(basename "$f")"
  done
  for key in task_score container_score archive_size evaluations invalid_evaluations threshold; do
    a=$(grep "\"$key\"" "$1/summary.json")
    b=$(grep "\"$key\"" "$2/summary.json")
    [ "$a" = "$b" ] || { echo "summary differs on $key: $a vs $b"; exit 1; }
  done
}

# the pid of rank R of the mpirun whose pid is $job
rank_pid() {
  for p in $(pgrep -P "$job"); do
    if tr '\0' '\n' < "/proc/$p/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$1"; then
      echo "$p"
      return
    fi
  done
}

wait_for_checkpoint() {  # run folder
  for _ in $(seq 1 1200); do
    [ -f "$1/checkpoint.bin" ] && return
    sleep 0.05
  done
  echo "no checkpoint in $1"
  exit 1
}

# waits at most $2 seconds for $job to end; prints how long it took
wait_job() {
  local t0=$SECONDS
  while kill -0 "$job" 2>/dev/null; do
    if [ $((SECONDS - t0)) -gt "$2" ]; then
      echo "$1: the job was still running after $2 s"
      exit 1
    fi
    sleep 0.1
  done
  wait "$job" 2>/dev/null && { echo "$1: the job ended with status 0"; exit 1; }
  job=
  echo "$1: the job ended $((SECONDS - t0)) s later"
}

cat > "$work/config.json" <<'JSON'
{"task": "forward", "variant": "ruda", "iterations": 10, "batch_size": 24, "target_size": 60,
 "encoder_max_epochs": 2, "encoder_first_gap": 3, "task_period": 5, "refill_period": 4,
 "checkpoint_iterations": 2, "seed": 5, "threads": 2}
JSON

case $mode in
equal)
  "$ruda" run --config "$work/config.json" --out "$work/local" > /dev/null 2>&1
  "${mpi[@]}" -np 3 "$ruda" run --config "$work/config.json" --out "$work/mpi" --threads 1 \
    > "$work/mpi.log" 2>&1 || { cat "$work/mpi.log"; exit 1; }
  same_results "$work/local" "$work/mpi"
  grep -q '"mpi_ranks": 3' "$work/mpi/summary.json"
  if "${mpi[@]}" -np 2 "$ruda" eval --random 1 > "$work/eval.log" 2>&1; then
    echo "ruda eval ran under mpirun"
    exit 1
  fi
  grep -q "ruda eval does not use MPI" "$work/eval.log"
  [ "$(grep -c 'ruda: error' "$work/eval.log")" -eq 1 ] || { cat "$work/eval.log"; exit 1; }

  "$ruda" bench --mpi --ranks 3 --rounds 1 --threads 2 --seconds 0.5 --episode-seconds 0.005 \
    --json > "$work/bench.json" 2> "$work/bench.log" || { cat "$work/bench.log"; exit 1; }
  rank0=$(python3 - "$work/bench.json" <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
assert report["episode_seconds"] == 0.005, report["episode_seconds"]
local, mpi = report["rows"]
assert mpi["ranks"] == 3 and local["ranks"] == 0
for key in ("evals_per_s", "rank0_us_per_evaluation", "rank0_ceiling_evals_per_s",
            "coordinator_us_per_eval", "caller_us_per_eval", "worker_us_per_eval"):
    assert mpi[key] > 0, key
assert abs(mpi["rank0_ceiling_evals_per_s"] * mpi["rank0_us_per_evaluation"] - 1e6) < 1
# the whole process's CPU holds the communication thread's (read at other moments: a margin)
assert mpi["rank0_us_per_evaluation"] >= 0.9 * mpi["coordinator_us_per_eval"]
assert local["identical_to_local"] and mpi["identical_to_local"], "MPI results differ"
print("%.1f" % mpi["rank0_us_per_evaluation"])
PY
  ) || { cat "$work/bench.json"; exit 1; }
  if "$ruda" bench --episode-seconds 0.1 --seconds 0.1 > "$work/short.log" 2>&1; then
    echo "--episode-seconds was taken without --mpi"
    exit 1
  fi
  grep -q "episode-seconds is for --mpi only" "$work/short.log"
  echo "3 ranks: identical to the local run; ruda eval refused under mpirun; bench --mpi on" \
    "1-step episodes identical to local, rank 0 at $rank0 us/evaluation"
  ;;
faults)
  sed -i 's/"iterations": 10/"iterations": 24/' "$work/config.json"
  "$ruda" run --config "$work/config.json" --out "$work/local" > /dev/null 2>&1

  # a worker killed: mpirun ends every rank and names it; 2 ranks resume
  "${mpi[@]}" -np 3 "$ruda" run --config "$work/config.json" --out "$work/killed" --threads 1 \
    > "$work/killed.log" 2>&1 &
  job=$!
  wait_for_checkpoint "$work/killed"
  sleep 0.3
  kill -9 "$(rank_pid 1)"
  wait_job "killed worker" 20
  grep -q "rank 1" "$work/killed.log" || { cat "$work/killed.log"; exit 1; }
  [ ! -f "$work/killed/summary.json" ] || { echo "finished before the kill: make it longer"; exit 1; }
  pgrep -f "$work/killed" && { echo "a rank was left running"; exit 1; }
  "${mpi[@]}" -np 2 "$ruda" run --resume "$work/killed" > "$work/resume.log" 2>&1 ||
    { cat "$work/resume.log"; exit 1; }
  same_results "$work/local" "$work/killed"

  # a worker stopped: the timeout finds it, names it, and the job ends; resumed without MPI
  "${mpi[@]}" -np 3 "$ruda" run --config "$work/config.json" --out "$work/stopped" --threads 1 \
    --mpi-timeout 2 > "$work/stopped.log" 2>&1 &
  job=$!
  wait_for_checkpoint "$work/stopped"
  kill -STOP "$(rank_pid 2)"
  wait_job "stopped worker" 30
  grep -q "MPI rank 2 on .* stopped answering" "$work/stopped.log" ||
    { cat "$work/stopped.log"; exit 1; }
  pgrep -f "$work/stopped" && { echo "a rank was left running"; exit 1; }
  "$ruda" run --resume "$work/stopped" > "$work/resume2.log" 2>&1 ||
    { cat "$work/resume2.log"; exit 1; }
  same_results "$work/local" "$work/stopped"
  echo "killed and stopped workers: jobs ended, ranks named, resumed runs identical"
  ;;
sweep)
  args=(sweep --tasks forward --variants hc,rmes --seeds 1 --iterations 6 --config "$work/config.json")
  "$ruda" "${args[@]}" --out "$work/local" > /dev/null 2>&1
  "${mpi[@]}" -np 3 "$ruda" "${args[@]}" --out "$work/mpi" > "$work/mpi.log" 2>&1 ||
    { cat "$work/mpi.log"; exit 1; }
  grep -q "one at a time over 3 MPI ranks" "$work/mpi.log"
  for run in forward-hc-s1 forward-rmes-s1; do
    same_results "$work/local/runs/$run" "$work/mpi/runs/$run"
  done
  [ -f "$work/mpi/analysis/report.md" ]
  echo "sweep under 3 ranks: identical runs, analysis written"
  ;;
*)
  echo "unknown mode $mode"
  exit 2
  ;;
esac
