#!/usr/bin/env bash
# Regenerates the solver study of docs/solver-comparison.md: every solver and the fitness ablation on
# config/study/full.yaml (every motion family + the showcase obstacle tasks), 25 seeds per task and arm
# at one evaluation budget, then the convergence plots.
#
# usage: scripts/solver_study.sh [--publish] [compare options...]
#   compare options override the suite's defaults, e.g. a reduced study:
#     scripts/solver_study.sh --seeds 5 --budget 20000
#   an interrupted study continues with --resume; a job array runs --shard K/N parts (docs/solver-comparison.md)
#   --publish copies summary.md, paired.md, runs.csv, convergence.csv (xz) and the plots into docs/solver-study/
#   and docs/img/ (what the doc shows).
# env: JUMP_BUILD_DIR (default build/), STUDY_OUT (default $JUMP_BUILD_DIR/study/full), STUDY_THREADS (default
#      nproc), STUDY_NICE (default 10).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${JUMP_BUILD_DIR:-$root/build}"
out="${STUDY_OUT:-$build_dir/study/full}"
publish=0
args=()
for a in "$@"; do
  if [[ "$a" == "--publish" ]]; then publish=1; else args+=("$a"); fi
done

if [[ ! -x "$build_dir/bin/jump_planner" ]]; then
  cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build_dir" --target jump_planner

nice -n "${STUDY_NICE:-10}" "$build_dir/bin/jump_planner" compare \
  --suite "$root/config/study/full.yaml" --out "$out" --threads "${STUDY_THREADS:-$(nproc)}" "${args[@]}"

/usr/bin/python3 "$root/scripts/plot_convergence.py" "$out" --mode priority --out "$out/convergence.png" \
  --feasible-share "$out/feasible-share.png"
# Seed-paired comparisons: the fitness ablation and the leading solvers against L-SHADE (sign tests).
/usr/bin/python3 "$root/scripts/study_paired.py" "$out" > "$out/paired.md"

if [[ $publish == 1 ]]; then
  dest="$root/docs/solver-study"
  mkdir -p "$dest" "$root/docs/img"
  cp "$out/summary.md" "$out/paired.md" "$out/runs.csv" "$dest/"
  xz -9 -T1 -c "$out/convergence.csv" > "$dest/convergence.csv.xz"  # the plots' data (~10 MB for the full study)
  cp "$out/convergence.png" "$root/docs/img/solver-convergence.png"
  cp "$out/feasible-share.png" "$root/docs/img/solver-feasible-share.png"
  echo "solver_study: published to $dest and docs/img/"
fi
echo "solver_study: results in $out"
