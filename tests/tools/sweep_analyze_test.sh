#!/usr/bin/env bash
# ruda sweep on a tiny grid (forward x {ruda, hc} x 2 seeds) runs, analyses, and on a second call
# skips the finished runs; ruda analyze writes every figure and table.
set -euo pipefail
ruda=$1
out=$2
rm -rf "$out"
mkdir -p "$out"
echo '{"batch_size": 16, "target_size": 40, "task_period": 2, "encoder_max_epochs": 3}' > "$out/small.json"
"$ruda" sweep --tasks forward --variants ruda,hc --seeds 1,2 --iterations 4 --jobs 2 \
  --config "$out/small.json" --out "$out/sweep" > "$out/first.log"
grep -q "4 runs, 4 to do" "$out/first.log"
"$ruda" sweep --tasks forward --variants ruda,hc --seeds 1,2 --iterations 4 --jobs 2 \
  --config "$out/small.json" --out "$out/sweep" > "$out/second.log"
grep -q "4 runs, 0 to do" "$out/second.log"

a="$out/sweep/analysis"
for f in report.md final.csv stats.csv; do [ -s "$a/$f" ] || { echo "missing $f"; exit 1; }; done
figures=(fig3-forward-task-score fig3-forward-container-score fig6-forward-duty_factor-coverage
         fig6-forward-body_orientation-coverage qd-metrics-forward)
for v in ruda hc; do
  figures+=("fig2-forward-$v-archive" "fig4-forward-$v-duty_factor" "fig5-forward-$v-body_orientation")
done
for f in "${figures[@]}"; do
  p="$a/figures/$f.png"
  [ "$(head -c 4 "$p" | tail -c 3)" = "PNG" ] || { echo "not a PNG: $p"; exit 1; }
  grep -q "figures/$f.png" "$a/report.md" || { echo "report does not show $f"; exit 1; }
done
[ "$(ls "$a/figures" | wc -l)" -eq ${#figures[@]} ] || { echo "unexpected figures"; exit 1; }
# one row per run; one comparison per metric (two variants)
[ "$(wc -l < "$a/final.csv")" -eq 5 ] || { echo "final.csv rows"; exit 1; }
[ "$(wc -l < "$a/stats.csv")" -eq 12 ] || { echo "stats.csv rows"; exit 1; }  # 11 metrics of forward
grep -q "^forward,task_score,hc,ruda,2,2," "$a/stats.csv" || { echo "stats.csv content"; exit 1; }
[ "$(head -1 "$a/data/curves-forward-ruda.csv")" = "iteration,task_median,task_q25,task_q75,container_median,container_q25,container_q75" ]
# the standard QD metrics: per iteration in each run's progress.csv, at the end in its
# summary.json, in final.csv and stats.csv, and as curves (one row per iteration of 4)
for d in "$out"/sweep/runs/*/; do
  head -1 "$d/progress.csv" | grep -q ',qd_score_duty_factor,coverage_duty_factor,qd_score_body_orientation,coverage_body_orientation,max_fitness,mean_fitness$' ||
    { echo "progress.csv lacks the QD metrics: $d"; exit 1; }
  grep -q '"qd_metrics"' "$d/summary.json" || { echo "summary.json lacks qd_metrics: $d"; exit 1; }
done
head -1 "$a/final.csv" | grep -q ',qd_score_duty_factor,qd_score_body_orientation,max_fitness,mean_fitness,' ||
  { echo "final.csv lacks the QD metrics"; exit 1; }
grep -q "^forward,qd_score_duty_factor,hc,ruda,2,2," "$a/stats.csv" || { echo "stats.csv lacks qd_score"; exit 1; }
head -1 "$a/data/qd-curves-forward-ruda.csv" | grep -q '^iteration,qd_score_duty_factor_median,qd_score_duty_factor_q25,' ||
  { echo "qd-curves header"; exit 1; }
[ "$(wc -l < "$a/data/qd-curves-forward-hc.csv")" -eq 5 ] || { echo "qd-curves rows"; exit 1; }
if ls -A "$a" | grep -q -E 'partial|\.gp|\.tmp-'; then echo "temporary files left"; exit 1; fi
# a path is data, never code: an --out holding backquotes, $() and quotes runs no command (gnuplot
# runs backquotes inside double-quoted strings) and gets every figure under its own name
hostile="$out/odd \`touch $out/MARK1\` \$(touch $out/MARK2) 'q\" %"
"$ruda" analyze "$out"/sweep/runs/* --out "$hostile" > "$out/hostile.log"
if [ -e "$out/MARK1" ] || [ -e "$out/MARK2" ]; then echo "a command in --out ran"; exit 1; fi
[ "$(ls "$hostile/figures" | wc -l)" -eq ${#figures[@]} ] || { echo "figures under a hostile --out"; exit 1; }
# the same through a whole sweep whose --out carries the commands
hostile_sweep="$out/sweep \`touch $out/MARK3\` \$(touch $out/MARK4)"
"$ruda" sweep --tasks forward --variants hc --seeds 1 --iterations 2 --jobs 1 \
  --config "$out/small.json" --out "$hostile_sweep" > "$out/hostile-sweep.log"
if [ -e "$out/MARK3" ] || [ -e "$out/MARK4" ]; then echo "a command in sweep --out ran"; exit 1; fi
[ -s "$hostile_sweep/analysis/report.md" ] || { echo "no analysis under a hostile sweep --out"; exit 1; }
# a user's folder: refused without --force and left as it was; with --force the analysis goes in
# beside the user's file; a folder holding a link is refused even with --force
mkdir -p "$out/mine" && echo "my notes" > "$out/mine/notes.md"
if "$ruda" analyze "$out"/sweep/runs/* --out "$out/mine" 2> "$out/mine.log"; then
  echo "analyze wrote into a user's folder"; exit 1
fi
grep -q "mine exists and is not empty: choose another --out, or give --force" "$out/mine.log"
[ "$(ls "$out/mine")" = "notes.md" ] || { echo "a refused analysis wrote files"; exit 1; }
"$ruda" analyze "$out"/sweep/runs/* --out "$out/mine" --force > "$out/mine-force.log"
[ -s "$out/mine/report.md" ] && [ "$(cat "$out/mine/notes.md")" = "my notes" ] ||
  { echo "analyze --force"; exit 1; }
mkdir -p "$out/elsewhere" && ln -s "$out/elsewhere" "$out/mine/data-link"
if "$ruda" analyze "$out"/sweep/runs/* --out "$out/mine" --force 2> "$out/link.log"; then
  echo "analyze accepted a folder holding a link"; exit 1
fi
grep -q "data-link is a symbolic link: ruda does not write through one" "$out/link.log"
# a folder that is not a finished run is refused
if "$ruda" analyze "$out/sweep/logs" 2> "$out/err.log"; then echo "accepted a non-run"; exit 1; fi
grep -q "is not a run folder" "$out/err.log"
echo "sweep and analysis complete"
