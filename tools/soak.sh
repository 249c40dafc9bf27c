#!/usr/bin/env bash
# Soak test of `ruda run`: one long forward/RUDA run, its memory and throughput sampled every few
# seconds, stopped with SIGINT after M minutes (it writes a checkpoint), then judged:
#   warm-up  until the archive first reaches 90 % of its target, or the first third of the run,
#            whichever is later;
#   memory   after warm-up, RSS (VmRSS) never above its value at the end of warm-up by more than
#            10 % plus a slack (see SLACK_KB below);
#   speed    evaluations per CPU-second of the process in the last quarter after warm-up at
#            least 0.85 x the first quarter's (CPU time, so that a neighbour slowing this shared
#            machine does not read as decay; the wall-clock medians are reported beside it). When
#            the last quarter is slower, the run goes on for one more quarter before it is
#            stopped, and fails only if that quarter is slower too: a neighbour's burst passes,
#            decay persists.
# Writes into DIR: soak.csv (elapsed_s, rss_kb, hwm_kb, cpu_ticks, iteration, archive_size,
# evals_per_s),
# checkpoints.txt (when run/checkpoint.bin was seen to change), config.json, the run folder run/
# and ruda's own output in ruda.log. Prints a short report;
# exit status 0 when it passes, 1 when it fails, 2 on a usage or set-up error. Needs no terminal.
#
#   tools/soak.sh [--minutes M] [--variant V] [--out DIR] [--ruda PATH] [--interval S]
#     --minutes   length of the run (default 2, CI-sized; use 30 or more for a real soak)
#     --variant   the QD variant (default ruda; CI's short soak uses rmes, see tests/CMakeLists)
#     --out       a new or empty folder (default results/soak-YYYYmmdd-HHMMSS)
#     --ruda      the binary (default build/ruda of this tree)
#     --interval  seconds between samples (default: the run's length / 60, within 1 ... 10)
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
minutes=2
variant=ruda
out=""
ruda="$here/build/ruda"
interval=""
usage() {
  sed -n '/^#   tools\/soak.sh/,/^#     --interval/p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}
while [ $# -gt 0 ]; do
  case $1 in
    --minutes) minutes=${2:?}; shift 2 ;;
    --variant) variant=${2:?}; shift 2 ;;
    --out) out=${2:?}; shift 2 ;;
    --ruda) ruda=${2:?}; shift 2 ;;
    --interval) interval=${2:?}; shift 2 ;;
    -h | --help) usage ;;
    *) echo "soak: unknown argument '$1'" >&2; usage ;;
  esac
done
[[ $minutes =~ ^[0-9]+([.][0-9]+)?$ ]] && awk -v m="$minutes" 'BEGIN { exit !(m > 0) }' ||
  { echo "soak: --minutes must be a positive number, got '$minutes'" >&2; exit 2; }
[ -x "$ruda" ] || { echo "soak: $ruda is not an executable (build it, or give --ruda)" >&2; exit 2; }
command -v python3 > /dev/null || { echo "soak: python3 is needed to judge the run" >&2; exit 2; }
duration=$(awk -v m="$minutes" 'BEGIN { printf "%d", m * 60 + 0.5 }')
if [ -z "$interval" ]; then
  interval=$(awk -v d="$duration" 'BEGIN { i = d / 60; if (i < 1) i = 1; if (i > 10) i = 10; printf "%g", i }')
fi
[ -n "$out" ] || out="results/soak-$(date +%Y%m%d-%H%M%S)"
if [ -e "$out" ] && [ -n "$(ls -A "$out")" ]; then
  echo "soak: $out exists and is not empty" >&2
  exit 2
fi
mkdir -p "$out"

# The archive's target and the batch are small so that the archive reaches its target within
# the first minute on two cores (~90 evaluations/s: 32 per iteration, ~0.4 s each). alpha is the
# paper's 5e-6 x 5000 / 200, so that size control acts at the pace it does at the paper's target.
# The run is stopped long before its last iteration; checkpoints keep their default cadence.
target=200
cat > "$out/config.json" <<JSON
{"task": "forward", "variant": "$variant", "iterations": 1000000, "batch_size": 32,
 "target_size": $target, "alpha": 1.25e-4, "seed": 1}
JSON

# memory slack beyond the 10 %: 8 MiB for what swings while nothing leaks: the auto-encoder's
# training buffers during an update (measured +12 MiB over ~160 MiB), the archive going above its
# target between refills (an elite is ~8 KiB with its streams), the allocator's per-thread arenas.
# Plus, when a periodic checkpoint (every 3 minutes by default) was written after warm-up, twice
# the checkpoint's size: encoding one holds several copies of it at once (CheckpointData's copy
# of the encoder state, the writer's string, its copy in encode_checkpoint), and glibc may keep
# two of them mapped afterwards (measured: RSS 159 -> 201 MiB, VmHWM 240 MiB, after checkpoints
# of 22 MB, back to 159 MiB later). So a 2-minute run catches a leak of ~200 KiB per iteration,
# a 30-minute one ~10 KiB per iteration.
SLACK_KB=8192

# the judge (python3 -c "$judge_py" MODE OUT TARGET MAIN_END ...): "slower" while the run goes
# on, printing the length of a confirmation quarter when the last quarter ran slower than the
# first; "full" at the end, printing the report
read -r -d '' judge_py <<'PY' || true
import csv, json, statistics, sys, os
mode, out, target, main_end = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[4])
every = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(os.path.join(out, "soak.csv")))]
# the judged run: the samples up to main_end; those after it, the confirmation quarter
rows = [r for r in every if r["elapsed_s"] <= main_end]
batch = json.load(open(os.path.join(out, "run", "config.json")))["batch_size"]
clock = os.sysconf("SC_CLK_TCK")
def per_cpu_second(window):
    if len(window) < 2 or window[-1]["cpu_ticks"] <= window[0]["cpu_ticks"]:
        return float("nan")
    evals = (window[-1]["iteration"] - window[0]["iteration"]) * batch
    return evals / ((window[-1]["cpu_ticks"] - window[0]["cpu_ticks"]) / clock)
total = rows[-1]["elapsed_s"] if rows else 0
target_reached = next((r["elapsed_s"] for r in rows if r["archive_size"] >= 0.9 * target), None)
warm = max(target_reached if target_reached is not None else total / 3, total / 3)
post = [r for r in rows if r["elapsed_s"] >= warm]
# throughput: evaluations per CPU-second of the process in the first and last quarter after
# warm-up, and (when one was run) in the confirmation quarter after the run
RATIO = 0.85  # the least a later quarter's rate may be, relative to the first's
c_first = c_last = c_confirm = q = float("nan")
slower = lambda c: c < RATIO * c_first  # False for NaN
if len(post) >= 4:
    t_w, t_e = post[0]["elapsed_s"], post[-1]["elapsed_s"]
    q = (t_e - t_w) / 4
    c_first = per_cpu_second([r for r in post if r["elapsed_s"] <= t_w + q])
    c_last = per_cpu_second([r for r in post if r["elapsed_s"] >= t_e - q])
    t_end = every[-1]["elapsed_s"]
    if t_end > main_end and slower(c_last):
        c_confirm = per_cpu_second([r for r in every if r["elapsed_s"] >= t_end - q])
if mode == "slower":  # while the run goes on: the length of a confirmation quarter, if one is due
    if len(rows) >= 8 and slower(c_last):
        print(f"{q:.1f}")
    sys.exit(0)

slack_kb, rc, stop_s = int(sys.argv[5]), int(sys.argv[6]), sys.argv[7]
failures = []
if rc != 130:
    failures.append(f"ruda exited with {rc} after SIGINT, expected 130")
if not os.path.exists(os.path.join(out, "run", "checkpoint.bin")):
    failures.append("no checkpoint.bin after SIGINT")
if len(rows) < 8:
    print(f"soak: FAIL: only {len(rows)} samples: run it longer")
    sys.exit(1)
if target_reached is None:
    failures.append(f"the archive never reached 90% of its target ({0.9 * target:.0f}); largest "
                    f"{max(r['archive_size'] for r in rows):.0f}")
if len(post) < 4:
    failures.append(f"only {len(post)} samples after warm-up: run it longer")

# memory: every sample after warm-up, the confirmation quarter's too
post_all = [r for r in every if r["elapsed_s"] >= warm]
peak_rss = max(r["rss_kb"] for r in every)
peak_hwm = max(r["hwm_kb"] for r in every)
rss_warm = post[0]["rss_kb"] if post else float("nan")
rss_end = every[-1]["rss_kb"]
rss_max_post = max(r["rss_kb"] for r in post_all) if post_all else float("nan")
checkpoints = [tuple(map(float, l.split())) for l in open(os.path.join(out, "checkpoints.txt"))]
late = [size for t, size in checkpoints if t >= warm]
if late:
    slack_kb += 2 * max(late) / 1024
limit = rss_warm * 1.10 + slack_kb
if post_all and rss_max_post > limit:
    failures.append(f"RSS grew after warm-up: {rss_max_post / 1024:.1f} MiB > "
                    f"{rss_warm / 1024:.1f} MiB x 1.10 + {slack_kb / 1024:.0f} MiB")

# the wall clock, reported beside: every iteration of progress.csv in the first and last quarter
# after warm-up (the samples say which iterations those are)
progress = list(csv.DictReader(open(os.path.join(out, "run", "progress.csv"))))
rate = {int(p["iteration"]): float(p["evals_per_s"]) for p in progress if p["evals_per_s"]}
first = last = []
if len(post) >= 4:
    def iterations(t_from, t_to):
        inside = [r["iteration"] for r in post if t_from <= r["elapsed_s"] <= t_to]
        return (int(min(inside)), int(max(inside))) if inside else (0, -1)
    a, b = iterations(t_w, t_w + q)
    c, d = iterations(t_e - q, t_e)
    first = [v for i, v in rate.items() if a <= i <= b]
    last = [v for i, v in rate.items() if c <= i <= d]
m_first = statistics.median(first) if first else float("nan")
m_last = statistics.median(last) if last else float("nan")
# the judgement: slower in the last quarter and, when a confirmation quarter followed, in it too
# (a neighbour's burst passes; decay persists)
if not first or not last or c_first != c_first or c_last != c_last:
    failures.append("too few iterations after warm-up to compare throughput")
elif slower(c_last) and (c_confirm != c_confirm or slower(c_confirm)):
    failures.append(f"throughput fell: {c_last:.1f} evaluations per CPU-second in the last "
                    f"quarter < {RATIO} x {c_first:.1f} in the first quarter after warm-up"
                    + (f", and {c_confirm:.1f} in the confirmation quarter" if c_confirm == c_confirm else ""))

iters = int(every[-1]["iteration"]) + 1
print(f"soak: {every[-1]['elapsed_s']:.0f} s, {iters} iterations, {len(every)} samples; archive target {target}, "
      + (f"90% reached at {target_reached:.0f} s" if target_reached is not None else "90% never reached")
      + f"; warm-up ends at {warm:.0f} s; archive at the end {every[-1]['archive_size']:.0f}")
print(f"  memory: peak RSS {peak_rss / 1024:.1f} MiB (VmHWM {peak_hwm / 1024:.1f} MiB); "
      f"RSS at warm-up end {rss_warm / 1024:.1f} MiB, highest after {rss_max_post / 1024:.1f} MiB, "
      f"at the end {rss_end / 1024:.1f} MiB (limit {limit / 1024:.1f} MiB: +10% +{slack_kb / 1024:.0f} MiB"
      + (f", {len(late)} periodic checkpoint(s) after warm-up" if late else "") + ")")
print(f"  throughput: {c_first:.1f} evaluations per CPU-second in the first quarter after "
      f"warm-up, {c_last:.1f} in the last ({c_last / c_first if c_first else float('nan'):.2f}x, "
      f"at least {RATIO}x); wall clock: median {m_first:.1f} evals/s over {len(first)} iterations, "
      f"{m_last:.1f} over {len(last)} ({m_last / m_first if m_first else float('nan'):.2f}x)")
if c_confirm == c_confirm:
    print(f"  confirmation quarter (the last one was slower; run {every[-1]['elapsed_s'] - main_end:.0f} s "
          f"longer): {c_confirm:.1f} evaluations per CPU-second ({c_confirm / c_first:.2f}x)")
print(f"  stop: SIGINT, exit {rc} after {stop_s} s, checkpoint "
      + ("written" if os.path.exists(os.path.join(out, "run", "checkpoint.bin")) else "MISSING"))
low = min((r["archive_size"] for r in post), default=float("nan"))
if post and low < 0.25 * target:
    print(f"  warning: after warm-up the archive fell to {low:.0f} elites (target {target}): the run "
          "stopped exercising a full archive (see threshold in run/progress.csv)")
print("  verdict: " + ("PASS" if not failures else "FAIL: " + "; ".join(failures)))
sys.exit(1 if failures else 0)
PY

"$ruda" run --config "$out/config.json" --out "$out/run" > "$out/ruda.log" 2>&1 < /dev/null &
pid=$!
# stopped early (an error, or ^C): let ruda write its checkpoint, then make sure it is gone
stop_ruda() {
  if kill -0 "$pid" 2> /dev/null; then
    kill -INT "$pid" 2> /dev/null || true
    for _ in $(seq 1 600); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2> /dev/null || true
  fi
}
trap stop_ruda EXIT
t0=$(date +%s.%N)
elapsed() { awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }
echo "soak: $minutes min of ruda run (forward, $variant, target $target), pid $pid, sampled every" \
  "${interval}s, into $out"

progress="$out/run/progress.csv"
echo "elapsed_s,rss_kb,hwm_kb,cpu_ticks,iteration,archive_size,evals_per_s" > "$out/soak.csv"
: > "$out/checkpoints.txt"
cols=""
last_ckpt=""
main_end=""  # elapsed seconds when the judged run ended (set then)
while :; do
  e=$(elapsed)
  if awk -v e="$e" -v d="$duration" 'BEGIN { exit !(e >= d) }'; then
    [ -z "$main_end" ] || break  # the confirmation quarter is over
    main_end=$e
    # the last quarter slower than the first: one more quarter before judging, so that a
    # neighbour's burst on this shared machine is told from decay, which persists
    q=$(python3 -c "$judge_py" slower "$out" "$target" "$main_end") || exit 2
    [ -n "$q" ] || break
    echo "soak: the last quarter ran slower than the first: ${q}s more to confirm"
    duration=$(awk -v e="$e" -v q="$q" 'BEGIN { printf "%.1f", e + q }')
  fi
  if ! kill -0 "$pid" 2> /dev/null; then
    rc=0
    wait "$pid" || rc=$?
    echo "soak: FAIL: ruda ended by itself after ${e}s (exit $rc); the end of $out/ruda.log:" >&2
    tail -n 5 "$out/ruda.log" >&2
    exit 1
  fi
  rss=$(awk '/^VmRSS:/ { print $2 }' "/proc/$pid/status" 2> /dev/null || true)
  hwm=$(awk '/^VmHWM:/ { print $2 }' "/proc/$pid/status" 2> /dev/null || true)
  cpu=$(awk '{ print $14 + $15 }' "/proc/$pid/stat" 2> /dev/null || true)  # utime + stime
  row=""
  if [ -s "$progress" ]; then
    if [ -z "$cols" ]; then
      # the columns by name, from the header
      cols=$(head -n 1 "$progress" | tr ',' '\n' |
        awk '$0 == "iteration" { i = NR } $0 == "archive_size" { a = NR } $0 == "evals_per_s" { s = NR }
             END { if (i && a && s) print i, a, s, NR }')
      [ -n "$cols" ] || { echo "soak: $progress lacks iteration, archive_size or evals_per_s" >&2; exit 2; }
    fi
    # the last complete row: a line is complete when another follows it ('#end' closes the file)
    row=$({ tail -c 8192 "$progress"; echo '#end'; } | awk -F, -v c="$cols" '
      BEGIN { split(c, k, " ") }
      NR > 1 && prev !~ /^iteration,/ && split(prev, f, ",") == k[4] { good = prev }
      { prev = $0 }
      END { if (good != "") { split(good, f, ","); print f[k[1]] "," f[k[2]] "," f[k[3]] } }')
  fi
  ckpt=$(stat -c '%Y %s' "$out/run/checkpoint.bin" 2> /dev/null || true)
  if [ -n "$ckpt" ] && [ "$ckpt" != "$last_ckpt" ]; then
    echo "$e ${ckpt#* }" >> "$out/checkpoints.txt"  # elapsed_s, bytes
    last_ckpt=$ckpt
  fi
  if [ -n "$rss" ] && [ -n "$cpu" ] && [ -n "$row" ]; then
    echo "$e,$rss,$hwm,$cpu,$row" >> "$out/soak.csv"
  fi
  sleep "$interval"
done

# stop: SIGINT, a checkpoint, status 130
t_stop=$(date +%s.%N)
kill -INT "$pid"
rc=0
for _ in $(seq 1 1200); do
  kill -0 "$pid" 2> /dev/null || break
  sleep 0.1
done
if kill -0 "$pid" 2> /dev/null; then
  echo "soak: FAIL: ruda still running 120 s after SIGINT" >&2
  exit 1
fi
wait "$pid" || rc=$?
trap - EXIT
stop_s=$(awk -v a="$t_stop" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')

python3 -c "$judge_py" full "$out" "$target" "$main_end" "$SLACK_KB" "$rc" "$stop_s"
