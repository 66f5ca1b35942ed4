#!/usr/bin/env bash
# ctest: a solver study survives interruption and splits over machines. Against one uninterrupted run:
#   - a study of 1 seed, resumed with 2 seeds, gives the same runs (timing columns aside) and convergence rows;
#   - a study killed mid-write (last run line cut short, convergence rows of unlisted runs) resumes to the same;
#   - shards 1/3, 2/3, 3/3 merged give the same runs in the same order;
#   - resuming with another budget, or merging a shard twice, is refused (exit 2) and changes nothing.
# usage: check_study_resume.sh JUMP_PLANNER_BINARY WORK_DIR
set -euo pipefail
bin="$1"
work="$2"
rm -rf "$work"
mkdir -p "$work"
cd "$work"
args=(--quick --solvers lshade,de,nlopt_direct_l --budget 400 --threads 2)
run() { "$bin" compare "${args[@]}" "$@" 2>> log.txt; }
# Deterministic columns of runs.csv (drop seconds, cpu_seconds, seconds_to_first_*): results, not timing.
runs_of() { cut -d, -f1-10,13,15-17,19- "$1/runs.csv"; }
conv_of() { cut -d, -f1-7 "$1/convergence.csv" | sort; }
same() {
  diff <(runs_of ref) <(runs_of "$1") > /dev/null || { echo "$1: runs.csv differs from the uninterrupted study"; diff <(runs_of ref) <(runs_of "$1") | head; exit 1; }
  diff <(conv_of ref) <(conv_of "$1") > /dev/null || { echo "$1: convergence.csv differs"; exit 1; }
}

run --seeds 2 --out ref
[[ $(($(wc -l < ref/runs.csv) - 1)) -eq 12 ]] || { echo "reference: expected 12 runs"; exit 1; }

run --seeds 1 --out grown
run --seeds 2 --out grown --resume
grep -q "resuming, 6 runs already done" log.txt || { echo "resume did not reuse the 6 finished runs"; exit 1; }
same grown

# An interrupted study: the first 7 run lines, half of the 8th, and every convergence row (the rows of the
# runs after the 7th belong to runs that must be redone, not counted twice).
mkdir killed
cp ref/study-meta.txt killed/
head -n 8 ref/runs.csv > killed/runs.partial.csv
sed -n 9p ref/runs.csv | head -c 20 >> killed/runs.partial.csv
cp ref/convergence.csv killed/convergence.partial.csv
run --seeds 2 --out killed --resume
[[ ! -e killed/runs.partial.csv ]] || { echo "killed: partial file left after completion"; exit 1; }
same killed

for k in 1 2 3; do run --seeds 2 --shard "$k/3" --out "shard$k"; done
"$bin" compare --merge merged shard1 shard2 shard3 2>> log.txt
same merged

before=$(md5sum grown/runs.csv)
if run --seeds 2 --budget 500 --out grown --resume; then echo "resume with another budget was accepted"; exit 1; fi
[[ "$(md5sum grown/runs.csv)" == "$before" ]] || { echo "refused resume changed runs.csv"; exit 1; }
if "$bin" compare --merge dup shard1 shard2 shard2 2>> log.txt; then echo "merge of a repeated shard was accepted"; exit 1; fi
if "$bin" compare "${args[@]}" --shard 4/3 --out bad 2>> log.txt; then echo "--shard 4/3 was accepted"; exit 1; fi
echo "study resume, shards and merge: OK"
