#!/usr/bin/env bash
# Runs every fuzz target (tests/fuzz) under libFuzzer for a while: tools/fuzz.sh BUILD [SECONDS]
# [--keep]. BUILD holds the libFuzzer binaries (cmake -DRUDA_FUZZ=ON with clang; tools/test.sh
# builds build-fuzz). Each target starts from its corpus in tests/fuzz/corpus/TARGET and is
# stopped after SECONDS (default 30); two run at a time. A finding (crash, sanitizer report, leak,
# timeout over 10 s, an allocation over 1 GiB, an undocumented exception) fails the script and
# leaves its reproducer in build/fuzz-findings/TARGET/: fix it, then add the file to the corpus so
# that every build replays it. --keep merges what the fuzzer found interesting into the corpora.
set -euo pipefail
cd "$(dirname "$0")/.."
build=$1
seconds=${2:-30}
keep=${3:-}
targets=(config genome_file npy checkpoint run_folder mjcf csv)
findings="$build/fuzz-findings"
rm -rf "$findings"
mkdir -p "$findings"

fuzz_one() {
  local t=$1 work scratch
  work=$(mktemp -d)
  scratch=$(mktemp -d)  # the targets' own files (TMPDIR), removed with the scratch corpus
  mkdir -p "$findings/$t"
  # new inputs go to a scratch corpus; the tracked one is only read
  if TMPDIR="$scratch" "$build/tests/fuzz_$t" "$work" "tests/fuzz/corpus/$t" -max_total_time="$seconds" \
      -timeout=10 -malloc_limit_mb=1024 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$findings/$t/" > "$findings/$t.log" 2>&1; then
    local runs
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$findings/$t.log" | grep -o '[0-9]*$')
    echo "fuzz $t: ${runs:-?} inputs in $seconds s, no findings"
    if [ "$keep" = "--keep" ]; then
      TMPDIR="$scratch" "$build/tests/fuzz_$t" -merge=1 "tests/fuzz/corpus/$t" "$work" > /dev/null 2>&1
    fi
    rm -rf "$work" "$scratch"
    return 0
  fi
  echo "fuzz $t: FINDING (log: $findings/$t.log, reproducer in $findings/$t/)"
  tail -n 30 "$findings/$t.log"
  rm -rf "$work" "$scratch"
  return 1
}

# each target alone on its core; LeakSanitizer's report at exit is part of the check
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0"
failed=0
pids=()
for t in "${targets[@]}"; do
  fuzz_one "$t" &
  pids+=($!)
  if [ ${#pids[@]} -ge "$(nproc)" ]; then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || failed=1; done
exit $failed
