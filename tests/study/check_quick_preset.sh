#!/usr/bin/env bash
# ctest: `jump_planner compare --quick` runs and every optimizer (DE variants, every NLopt adapter,
# GN_AGS as a not-applicable row) produced a row per task in runs.csv and in summary.md.
# usage: check_quick_preset.sh JUMP_PLANNER_BINARY WORK_DIR
set -euo pipefail
bin="$1"
work="$2"
rm -rf "$work"
mkdir -p "$work"
"$bin" compare --quick --threads 2 --out "$work/out" 2> "$work/log.txt" || { cat "$work/log.txt"; exit 1; }
runs="$work/out/runs.csv"
summary="$work/out/summary.md"
[[ -s "$runs" && -s "$summary" && -s "$work/out/convergence.csv" ]] || { echo "missing outputs"; exit 1; }

# Every optimizer jump_planner lists must appear, in priority mode, on every task.
mapfile -t solvers < <("$bin" compare --list-solvers)
[[ ${#solvers[@]} -ge 13 ]] || { echo "expected >= 13 optimizers, got ${#solvers[@]}: ${solvers[*]}"; exit 1; }
mapfile -t tasks < <(tail -n +2 "$runs" | cut -d, -f1 | sort -u)
[[ ${#tasks[@]} -eq 2 ]] || { echo "expected 2 tasks, got ${tasks[*]}"; exit 1; }
fail=0
for s in "${solvers[@]}"; do
  for t in "${tasks[@]}"; do
    n=$(awk -F, -v s="$s" -v t="$t" 'NR > 1 && $1 == t && $3 == s && $4 == "priority"' "$runs" | wc -l)
    if [[ $n -ne 1 ]]; then echo "solver $s task $t: $n rows in runs.csv (want 1)"; fail=1; fi
  done
  grep -q "^| $s | priority |" "$summary" || { echo "solver $s: no row in summary.md"; fail=1; }
done
# The fitness ablation arms of the preset.
for m in flat_penalty feasibility_rules priority@paper; do
  grep -q "^| lshade | $m |" "$summary" || { echo "no lshade:$m row in summary.md"; fail=1; }
done
# GN_AGS is reported as not applicable (n = 12 > 10), with zero evaluations, not hidden.
ags=$(awk -F, 'NR > 1 && $3 == "nlopt_ags"' "$runs")
grep -q "not applicable" <<< "$ags" || { echo "nlopt_ags not reported as not applicable: $ags"; fail=1; }
grep -q "^| nlopt_ags | priority | n/a" "$summary" || { echo "nlopt_ags n/a row missing in summary.md"; fail=1; }
# Every other run used evaluations within the budget (1500) and at least one.
bad=$(awk -F, 'NR > 1 && $3 != "nlopt_ags" && ($10 < 1 || $10 > 1500)' "$runs")
[[ -z "$bad" ]] || { echo "runs outside the budget: $bad"; fail=1; }
# The paired comparison script reads the study: every ablation arm against the baseline, and its pooled line.
paired="$work/out/paired.md"
/usr/bin/python3 "$(dirname "${BASH_SOURCE[0]}")/../../scripts/study_paired.py" "$work/out" > "$paired" ||
  { echo "study_paired.py failed"; fail=1; }
for m in flat_penalty feasibility_rules priority@paper; do
  grep -q "^### lshade:$m against lshade:priority" "$paired" || { echo "no paired table for lshade:$m"; fail=1; }
done
[[ $(grep -c '^| \*\*all tasks\*\* |' "$paired") -ge 3 ]] || { echo "paired.md lacks the pooled lines"; fail=1; }
exit $fail
