#!/usr/bin/env bash
# A run's sustained throughput against `ruda bench` on the same machine, measured side by side:
# K benches, one `ruda run`, K more benches, so that the machine's drift (a shared machine's
# bench moves by 10 % within the hour) shows in the spread instead of in the ratio. Prints each
# bench, their median, the run's evaluations/s over its whole wall time, the ratio to the median
# (and to the slowest and fastest bench), and where the run's time went (progress.csv).
# Exit status 0, 2 on a usage error; when ruda fails, its status and its last line of output.
#
#   tools/run_against_bench.sh [--ruda PATH] [--task T] [--variant V] [--iterations N]
#                              [--seed S] [--threads T] [--benches K] [--seconds S] [--out DIR]
#     defaults: build/ruda of this tree, forward, ruda, 200 iterations, seed 1, 2 threads,
#     3 benches before and after of 8 s each, DIR = results/run-against-bench-YYYYmmdd-HHMMSS
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
ruda="$here/build/ruda"
task=forward variant=ruda iterations=200 seed=1 threads=2 benches=3 seconds=8 out=""
usage() { echo "usage: $0 [--ruda PATH] [--task T] [--variant V] [--iterations N] [--seed S] [--threads T] [--benches K] [--seconds S] [--out DIR]" >&2; exit 2; }
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || usage
  case "$1" in
    --ruda) ruda=$2 ;;
    --task) task=$2 ;;
    --variant) variant=$2 ;;
    --iterations) iterations=$2 ;;
    --seed) seed=$2 ;;
    --threads) threads=$2 ;;
    --benches) benches=$2 ;;
    --seconds) seconds=$2 ;;
    --out) out=$2 ;;
    *) usage ;;
  esac
  shift 2
done
[[ "$benches" =~ ^[1-9][0-9]*$ ]] || { echo "$0: --benches must be a whole number >= 1, not '$benches'" >&2; exit 2; }
[ -x "$ruda" ] || { echo "$0: no ruda binary at $ruda (build it: tools/setup.sh)" >&2; exit 2; }
out=${out:-$here/results/run-against-bench-$(date +%Y%m%d-%H%M%S)}
if [ -e "$out" ] && [ -n "$(ls -A "$out" 2>/dev/null)" ]; then
  echo "$0: $out exists and is not empty" >&2
  exit 2
fi
mkdir -p "$out"

# runs ruda, its standard output into OUT and its errors into ERR (the same file when ERR is
# OUT); on failure says so in one line (ruda's last) and exits with ruda's status
ruda_to() {  # OUT ERR ARGS...
  local to=$1 err=$2 rc=0
  shift 2
  if [ "$err" = "$to" ]; then
    "$ruda" "$@" > "$to" 2>&1 || rc=$?
  else
    "$ruda" "$@" > "$to" 2> "$err" || rc=$?
  fi
  if [ "$rc" != 0 ]; then
    echo "$0: ruda $1 failed (status $rc): $(tail -n 1 "$err")" >&2
    exit "$rc"
  fi
}
bench() {  # NAME
  ruda_to "$out/bench-$1.json" "$out/bench-$1.log" bench --threads "$threads" \
    --seconds "$seconds" --json
}
for ((i = 1; i <= benches; i++)); do bench "before-$i"; done
ruda_to "$out/run.log" "$out/run.log" run --task "$task" --variant "$variant" \
  --iterations "$iterations" --seed "$seed" --threads "$threads" --out "$out/run"
for ((i = 1; i <= benches; i++)); do bench "after-$i"; done

python3 - "$out" <<'EOF'
import csv, glob, json, os, statistics, sys
out = sys.argv[1]
names = [os.path.basename(f)[6:-5] for f in glob.glob(os.path.join(out, "bench-*.json"))]
names.sort(key=lambda n: (not n.startswith("before"), int(n.rsplit("-", 1)[1])))
rates = {n: json.load(open(os.path.join(out, f"bench-{n}.json")))["evals_per_s"] for n in names}
summary = json.load(open(os.path.join(out, "run", "summary.json")))
rows = list(csv.DictReader(open(os.path.join(out, "run", "progress.csv"))))
median = statistics.median(rates.values())
run = summary["evals_per_s"]
for name, r in rates.items():
    print(f"bench {name:10s} {r:8.1f} evaluations/s")
print(f"bench median     {median:8.1f}  (spread {min(rates.values()):.1f} - {max(rates.values()):.1f})")
print(f"run              {run:8.1f} evaluations/s over {summary['wall_s']:.0f} s, "
      f"{summary['evaluations']} evaluations")
print(f"run / bench      {run / median:8.2f}  (against the fastest and slowest bench: "
      f"{run / max(rates.values()):.2f} - {run / min(rates.values()):.2f})")
parts = {k: sum(float(r[k + "_seconds"]) for r in rows)
         for k in ("evaluation", "encoder", "archive")}
wall = sum(float(r["seconds"]) for r in rows)
print("where it went     " + ", ".join(f"{k} {s:.0f} s ({100 * s / wall:.0f} %)"
                                      for k, s in parts.items()))
EOF
echo "files in $out"
