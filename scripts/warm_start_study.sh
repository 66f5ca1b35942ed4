#!/usr/bin/env bash
# Warm start against a cold start on held-out tasks between a library's entries (docs/library.md, "Warm start").
# Usage: scripts/warm_start_study.sh LIBRARY_DIR [SEEDS] [BUDGET] [WARM_BUDGET]
#   (defaults: 3 seeds, 60000 evaluations, the warm runs the same budget)
# Prints one row per task and mode: median evaluations and seconds to the first feasible design over the
# seeds, feasible runs, and the median final energy. Runs on 2 threads (results do not depend on it).
set -euo pipefail
lib=${1:?library directory}
seeds=${2:-3}
budget=${3:-60000}
warm_budget=${4:-$budget}
bin=${JUMP_BUILD_DIR:-build}/bin/jump_planner
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# Held out: between the small library's entries (config/library/small.yaml), never equal to one.
tasks=(
  "front_jump|--family front_jump --distance 0.36"
  "rear_jump|--family rear_jump --distance -0.35"
  "left_jump|--family left_jump --distance 0.34"
  "right_jump|--family right_jump --distance -0.35"
  "yaw_spin|--family yaw_spin --rotation 2.356"
  "back_flip|--family back_flip --distance -0.1"
  "front_flip|--family front_flip --distance 0.25"
  "left_flip|--family left_flip --distance 0.35"
  "right_flip|--family right_flip --distance -0.35"
)
printf '%-11s %-5s %9s %10s %9s %9s\n' task mode feasible evals_ff s_ff energy_J
for t in "${tasks[@]}"; do
  name=${t%%|*}
  flags=${t#*|}
  for mode in cold warm; do
    extra=(--budget "$budget")
    [[ $mode == warm ]] && extra=(--budget "$warm_budget" --warm-start "$lib")
    for s in $(seq 1 "$seeds"); do
      # shellcheck disable=SC2086
      "$bin" plan $flags --seed "$s" --threads 2 --quiet --json --out "$out" \
        "${extra[@]}" >"$out/$name.$mode.$s.json" 2>/dev/null || true
    done
    python3 - "$out" "$name" "$mode" <<'PY'
import glob, json, statistics, sys
out, name, mode = sys.argv[1:]
rows = [json.load(open(f)) for f in sorted(glob.glob(f"{out}/{name}.{mode}.*.json"))]
ff = [r for r in rows if r["evaluations_to_first_feasible"] >= 0]
med = lambda v: statistics.median(v) if v else float("nan")
print(f"{name:<11} {mode:<5} {len([r for r in rows if r['feasible']]):>4}/{len(rows):<4} "
      f"{med([r['evaluations_to_first_feasible'] for r in ff]):>10.0f} "
      f"{med([r['seconds_to_first_feasible'] for r in ff]):>9.3f} "
      f"{med([r['energy_j'] for r in rows if r['feasible']]):>9.2f}")
PY
  done
done
