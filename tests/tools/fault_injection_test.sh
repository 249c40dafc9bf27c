#!/usr/bin/env bash
# Fault injection on `ruda run`: SIGKILL at random moments (start-up, mid-iteration, in the middle
# of a checkpoint write) with resumes until the run ends; SIGTERM and SIGINT; an output on a
# read-only file system; a full disk. After every fault the run folder must hold complete files
# only (config.json, progress.csv, checkpoint.bin, summary.json), and every resumed run must end
# with the archive and scores of an uninterrupted run, byte for byte.
#   usage: fault_injection_test.sh RUDA
# The read-only and full-disk cases mount small tmpfs (root); where mount is not permitted, or
# with FAULT_INJECTION_NO_MOUNT=1, they fall back to --out under /proc and to ulimit -f.
set -euo pipefail
ruda=$1
t_start=$SECONDS
work=$(mktemp -d)
mounts=()
pid=""
cleanup() {
  if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then
    kill -9 "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  fi
  for m in "${mounts[@]}"; do umount "$m" 2>/dev/null || umount -l "$m" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
# a way in which ruda does not behave as required: said now, the test goes on and fails at the end
problems=()
problem() {
  echo "PROBLEM: $*" >&2
  problems+=("$*")
}
shopt -s nullglob
# a random integer in [lo, hi]
rand_between() { echo $(($1 + RANDOM % ($2 - $1 + 1))); }
sleep_ms() { sleep "$(printf '%d.%03d' $(($1 / 1000)) $(($1 % 1000)))"; }
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }'; }
tmp_files() { find "$1" -name '*.tmp-*' 2>/dev/null | sort; }
# the number of temporary files in a run folder, in REPLY (no subshell: polled in a tight loop)
count_tmp() {
  local f=("$1"/*.tmp-* "$1"/archive/*.tmp-*)
  REPLY=${#f[@]}
}
# the lines of a file that start with "ruda: error:"
error_lines() { grep -c '^ruda: error:' "$1" || true; }

write_config() {  # ITERATIONS
  cat > "$work/config.json" <<JSON
{"task": "forward", "variant": "ruda", "iterations": $1, "batch_size": 16, "target_size": 60,
 "encoder_max_epochs": 2, "encoder_first_gap": 3, "task_period": 5, "refill_period": 4,
 "checkpoint_iterations": 1, "seed": 3, "threads": 2, "alpha": 4e-4}
JSON
}

# every file of a run folder complete: nothing truncated or half-written under a final name
check_state() {  # DIR WHEN
  local d=$1 when=$2
  python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$d/config.json" 2>/dev/null ||
    fail "$when: $d/config.json does not parse as JSON"
  if [ -e "$d/checkpoint.bin" ]; then
    [ -s "$d/checkpoint.bin" ] || fail "$when: $d/checkpoint.bin is empty"
    [ "$(head -c 8 "$d/checkpoint.bin")" = RUDACKP1 ] || fail "$when: checkpoint.bin lacks its magic"
  fi
  if [ -e "$d/progress.csv" ]; then
    [ -s "$d/progress.csv" ] || fail "$when: $d/progress.csv is empty (no header)"
    [ "$(tail -c 1 "$d/progress.csv" | od -An -c | tr -d ' ')" = '\n' ] ||
      fail "$when: $d/progress.csv does not end with a newline (a half-written row)"
    awk -F, 'NR == 1 { n = NF; next }
             NF != n { printf "line %d has %d fields, the header %d\n", NR, NF, n; bad = 1 }
             END { exit bad }' "$d/progress.csv" >&2 ||
      fail "$when: $d/progress.csv has a malformed row"
  fi
  for j in "$d/summary.json" "$d/archive/index.json"; do
    if [ -e "$j" ]; then
      python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$j" 2>/dev/null ||
        fail "$when: $j does not parse as JSON"
    fi
  done
}

# the results of run folder $2 equal the uninterrupted run's ($1)
same_results() {  # A X WHAT
  local a=$1 x=$2 what=$3 f key la lx
  [ -f "$x/summary.json" ] || fail "$what: no summary.json"
  for f in "$a"/archive/*; do
    cmp -s "$f" "$x/archive/${f##*/}" || fail "$what: archive/${f##*/} differs from the uninterrupted run's"
  done
  for key in task_score container_score archive_size evaluations invalid_evaluations threshold; do
    la=$(grep "\"$key\"" "$a/summary.json")
    lx=$(grep "\"$key\"" "$x/summary.json")
    [ "$la" = "$lx" ] || fail "$what: summary differs on $key: $la vs $lx"
  done
  la=$(wc -l < "$a/progress.csv")
  lx=$(wc -l < "$x/progress.csv")
  [ "$la" = "$lx" ] || fail "$what: progress.csv has $lx lines, the uninterrupted run's $la"
}

# ---------------------------------------------------------------------------------------------
# a. SIGKILL campaign: kill, check the folder, resume (1 and 2 threads in turn), until it ends
want_kills=12 min_kills=10
iterations=40
for attempt in 1 2 3; do
  write_config "$iterations"
  A=$work/whole B=$work/killed
  rm -rf "$A" "$B"
  t0=$(now)
  "$ruda" run --config "$work/config.json" --out "$A" > "$work/whole.log" 2>&1 ||
    { cat "$work/whole.log"; fail "the uninterrupted run failed"; }
  whole_s=$(since "$t0")

  kills=0 during_write=0 resumes=0 restarts=0
  declare -A seen_tmp=() by_mode=()
  t_campaign=$(now)
  "$ruda" run --config "$work/config.json" --out "$B" > "$work/bg.log" 2>&1 &
  pid=$!
  # what continues the run in $B, started in the background
  launch_next() {
    if [ -e "$B/config.json" ]; then
      resumes=$((resumes + 1))
      "$ruda" run --resume "$B" --threads $((1 + resumes % 2)) > "$work/bg.log" 2>&1 &
    else
      restarts=$((restarts + 1))  # killed before the folder was a run folder: start it again
      "$ruda" run --config "$work/config.json" --out "$B" > "$work/bg.log" 2>&1 &
    fi
    pid=$!
  }
  while :; do
    if ((kills < want_kills)); then
      # the first kill lands in the fresh run's first write (config.json), the others at random
      if ((kills == 0)); then mode=first-write; else
        case $((RANDOM % 5)) in
          0) mode=start-up ;;
          1 | 2) mode=in-a-write ;;
          *) mode=mid-iteration ;;
        esac
      fi
      case $mode in
        start-up) sleep_ms "$(rand_between 0 400)" ;;  # model, config, checkpoint being read
        first-write | in-a-write)  # as soon as a new temporary file appears, or a little later
          count_tmp "$B"
          before=$REPLY
          deadline=$((SECONDS + 20))
          while kill -0 "$pid" 2>/dev/null && ((SECONDS < deadline)); do
            count_tmp "$B"
            ((REPLY > before)) && break
            [ "$mode" = first-write ] || sleep 0.002
          done
          [ "$mode" = first-write ] || sleep_ms "$(rand_between 0 25)"
          ;;
        mid-iteration) sleep_ms "$(rand_between 300 1500)" ;;
      esac
      kill -9 "$pid" 2>/dev/null || true
    fi
    rc=0
    { wait "$pid"; } 2>/dev/null || rc=$?
    pid=""
    if [ -f "$B/summary.json" ]; then
      [ "$rc" -eq 0 ] || [ "$rc" -eq 137 ] || { cat "$work/bg.log"; fail "the last resume exited with $rc"; }
      break
    fi
    [ "$rc" -eq 137 ] || { cat "$work/bg.log"; fail "run or resume exited with $rc without finishing"; }
    kills=$((kills + 1))
    by_mode[$mode]=$((${by_mode[$mode]:-0} + 1))
    # what the kill left: complete files, maybe the temporary file of a write it interrupted
    new_tmp=0
    while read -r t; do
      [ -n "$t" ] || continue
      if [ -z "${seen_tmp[$t]:-}" ]; then
        seen_tmp[$t]=1
        new_tmp=1
      fi
    done < <(tmp_files "$B")
    during_write=$((during_write + new_tmp))
    # killed before config.json was complete: launch_next starts the same `ruda run --out` again,
    # which must take the folder up (it holds only a temporary file), or the campaign fails
    [ -e "$B/config.json" ] && check_state "$B" "after kill $kills ($mode)"
    launch_next
  done
  campaign_s=$(since "$t_campaign")
  if ((kills >= min_kills)); then break; fi
  echo "the run finished after only $kills kills: again with twice the iterations"
  iterations=$((iterations * 2))
done
((kills >= min_kills)) || fail "only $kills kills landed before the run finished"
check_state "$B" "at the end"
same_results "$A" "$B" "killed $kills times and resumed"
leftover=$(tmp_files "$B" | wc -l)
leftover_kb=$(tmp_files "$B" | xargs -r du -ck | tail -n 1 | cut -f1)
modes=$(for m in "${!by_mode[@]}"; do printf '%s %s, ' "${by_mode[$m]}" "$m"; done)
echo "a. $kills SIGKILLs (${modes%, }; $during_write left a temporary file: kills during a" \
  "write), $resumes resumes on 1 and 2 threads, $restarts fresh starts, ${campaign_s}s" \
  "(uninterrupted: ${whole_s}s, $iterations iterations): identical results"
echo "   temporary files left in the run folder at the end: $leftover (${leftover_kb:-0} KiB)"

# the checks above rely on a damaged checkpoint being refused: make sure it is
cp -a "$B" "$work/damaged"
rm -f "$work/damaged/summary.json"
size=$(stat -c %s "$work/damaged/checkpoint.bin")
truncate -s $((size / 2)) "$work/damaged/checkpoint.bin"
rc=0
"$ruda" run --resume "$work/damaged" > "$work/damaged.log" 2>&1 || rc=$?
[ "$rc" -ne 0 ] && grep -q '^ruda: error:.*checkpoint' "$work/damaged.log" ||
  { cat "$work/damaged.log"; fail "a truncated checkpoint.bin was not refused (exit $rc)"; }
echo "   a truncated checkpoint is refused: $(grep '^ruda: error:' "$work/damaged.log")"

# ---------------------------------------------------------------------------------------------
# b. SIGTERM and SIGINT: a final checkpoint, exit status 130, then a resume that ends identically
for sig in TERM INT; do
  d=$work/sig$sig
  "$ruda" run --config "$work/config.json" --out "$d" > "$work/sig.out" 2> "$work/sig.err" &
  pid=$!
  for _ in $(seq 1 1200); do
    [ -f "$d/checkpoint.bin" ] && break
    sleep 0.05
  done
  [ -f "$d/checkpoint.bin" ] || fail "SIG$sig: no checkpoint after 60 s"
  t0=$(now)
  kill -s "$sig" "$pid"
  for _ in $(seq 1 300); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  if kill -0 "$pid" 2>/dev/null; then
    problem "SIG$sig: still running 30 s after the signal (killed)"
    kill -9 "$pid"
  fi
  rc=0
  { wait "$pid"; } 2>/dev/null || rc=$?
  pid=""
  exit_s=$(since "$t0")
  [ -f "$d/summary.json" ] && fail "SIG$sig: the run had finished before the signal: make it longer"
  [ "$rc" -eq 130 ] || problem "SIG$sig: exit status $rc, expected 130 (stderr: $(tail -n 2 "$work/sig.err"))"
  said=$(grep -m1 'interrupted at iteration' "$work/sig.err" | sed 's/:.*//' || true)
  [ -n "$said" ] || problem "SIG$sig: no 'interrupted at iteration' on stderr: $(cat "$work/sig.err")"
  [ -s "$d/checkpoint.bin" ] || fail "SIG$sig: no checkpoint.bin"
  check_state "$d" "after SIG$sig"
  [ -z "$(tmp_files "$d")" ] || problem "SIG$sig: temporary files left: $(tmp_files "$d")"
  [ "$sig" = TERM ] && cp -a "$d" "$work/interrupted"
  "$ruda" run --resume "$d" > "$work/sig.log" 2>&1 || { cat "$work/sig.log"; fail "SIG$sig: resume failed"; }
  same_results "$A" "$d" "SIG$sig and resumed"
  echo "b. SIG$sig: exit $rc after ${exit_s}s ($said); resumed: identical results"
done

# ---------------------------------------------------------------------------------------------
# c. read-only output: refused before any work, in one line, with nothing created; a resume
#    refused with every file unchanged
one_error_line() {  # FILE WHAT: exactly one line on stderr, "ruda: error: ..."
  [ "$(wc -l < "$1")" -eq 1 ] && [ "$(error_lines "$1")" -eq 1 ] ||
    problem "$2: stderr is not one 'ruda: error:' line: $(cat "$1")"
}
ro=$work/ro
mkdir "$ro"
if [ -z "${FAULT_INJECTION_NO_MOUNT:-}" ] && mount -t tmpfs -o ro,size=1m tmpfs "$ro" 2>/dev/null; then
  mounts+=("$ro")
  how="a read-only tmpfs"
  targets=("$ro/run" "$ro")
else
  how="/proc (mount not permitted)"
  targets=("/proc/ruda-test-$$")
fi
for target in "${targets[@]}"; do
  rc=0
  "$ruda" run --config "$work/config.json" --out "$target" > "$work/ro.out" 2> "$work/ro.err" || rc=$?
  [ "$rc" -ne 0 ] || problem "read-only: --out $target succeeded"
  one_error_line "$work/ro.err" "read-only --out $target"
  [ ! -s "$work/ro.out" ] || problem "read-only: output on stdout: $(cat "$work/ro.out")"
  if [ "$target" = "$ro" ]; then
    [ -z "$(ls -A "$ro")" ] || problem "read-only: something was created in $ro"
  else
    [ ! -e "$target" ] || problem "read-only: $target was created"
  fi
  echo "c. --out $target on $how: exit $rc, $(cat "$work/ro.err")"
done
if [ "$how" = "a read-only tmpfs" ]; then
  umount "$ro"
  mount -t tmpfs -o size=$(($(du -sk "$work/interrupted" | cut -f1) + 1024))k tmpfs "$ro"
  cp -a "$work/interrupted" "$ro/run"
  mount -o remount,ro "$ro"
  sums() { (cd "$ro/run" && find . -exec stat -c '%n %s %Y' {} + | sort && find . -type f -exec sha256sum {} + | sort); }
  before=$(sums)
  rc=0
  "$ruda" run --resume "$ro/run" > "$work/ro.out" 2> "$work/ro.err" || rc=$?
  [ "$rc" -ne 0 ] || problem "read-only: --resume succeeded"
  one_error_line "$work/ro.err" "read-only --resume"
  [ "$before" = "$(sums)" ] || problem "read-only resume: the run folder changed"
  echo "c. --resume of a checkpointed folder on a read-only tmpfs: exit $rc, $(cat "$work/ro.err")" \
    "(files unchanged)"
else
  echo "c. --resume of a folder on a read-only file system: skipped (no tmpfs mount)"
fi

# ---------------------------------------------------------------------------------------------
# d. a full disk: room for config.json, progress.csv and one checkpoint but not two (a new
#    checkpoint is written beside the previous one, then renamed over it)
ckpt=$(stat -c %s "$A/checkpoint.bin")
full=$work/full
mkdir "$full"
rc=0
size_k=$((ckpt * 3 / 2 / 1024 + 64))
if [ -z "${FAULT_INJECTION_NO_MOUNT:-}" ] && mount -t tmpfs -o size=${size_k}k tmpfs "$full" 2>/dev/null; then
  mounts+=("$full")
  how="a ${size_k} KiB tmpfs (a checkpoint is $ckpt bytes)"
  kept=1  # the first checkpoint fits, and must be kept when the second does not
  timeout 300 "$ruda" run --config "$work/config.json" --out "$full/run" \
    > "$work/full.out" 2> "$work/full.err" || rc=$?
else
  # a limit on each file's size, below a checkpoint's: the first checkpoint cannot be written
  size_k=$((ckpt / 2 / 1024))
  how="ulimit -f $size_k (mount not permitted; a checkpoint is $ckpt bytes)"
  kept=0
  (ulimit -f "$size_k" && exec timeout 300 "$ruda" run --config "$work/config.json" --out "$full/run") \
    > "$work/full.out" 2> "$work/full.err" || rc=$?
fi
message=$(grep '^ruda: error:' "$work/full.err" || true)
echo "d. disk full on $how: exit $rc, ${message:-no error message}"
[ "$rc" -ne 124 ] || fail "disk full: still running after 300 s"
if [ "$rc" -eq 0 ]; then
  problem "disk full on $how: the run succeeded"
elif [ "$rc" -gt 128 ]; then
  problem "disk full on $how: killed by signal $((rc - 128)) (SIG$(kill -l $((rc - 128)))) instead" \
    "of an error message"
else
  [ "$(error_lines "$work/full.err")" -eq 1 ] || problem "disk full: not one 'ruda: error:' line: $(cat "$work/full.err")"
  grep -q '^ruda: error:.*checkpoint\.bin' "$work/full.err" ||
    problem "disk full: the error does not name checkpoint.bin: $message"
fi
check_state "$full/run" "after the disk filled"
[ ! -e "$full/run/summary.json" ] || problem "disk full: a summary.json was written"
left=$(tmp_files "$full/run")
[ -z "$left" ] || problem "disk full: temporary files left, taking the space: $left ($(du -ck $left | tail -n 1 | cut -f1) KiB)"
if [ "$kept" -eq 1 ] && [ ! -s "$full/run/checkpoint.bin" ]; then
  problem "disk full: the earlier checkpoint was not kept"
fi
# what is left is a state to go on from: a copy on a roomy disk resumes to the same results
cp -a "$full/run" "$work/full-copy"
rm -f "$work/full-copy"/*.tmp-*
"$ruda" run --resume "$work/full-copy" > "$work/full.log" 2>&1 ||
  { cat "$work/full.log"; fail "disk full: the resume of a copy failed"; }
same_results "$A" "$work/full-copy" "disk full, resumed elsewhere"
if [ -s "$full/run/checkpoint.bin" ]; then
  echo "   the folder kept a valid checkpoint ($(stat -c %s "$full/run/checkpoint.bin") bytes);" \
    "resumed elsewhere: identical results"
else
  echo "   the folder kept config.json and progress.csv (no checkpoint yet); resumed elsewhere:" \
    "identical results"
fi

echo "fault injection: $kills kills, $during_write during a write, $resumes resumes," \
  "$((SECONDS - t_start)) s; ${#problems[@]} problem(s)"
if [ "${#problems[@]}" -gt 0 ]; then
  printf 'PROBLEM: %s\n' "${problems[@]}"
  exit 1
fi
