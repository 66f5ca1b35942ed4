#!/usr/bin/env bash
# The main job: install, build, build the small library if missing, run a back flip and a window jump in
# MuJoCo with the controller in the loop, print the metrics and write the pictures (results/).
#   JUMP_LIBRARY_DIR  library to use/build (default results/library-small)
#   JUMP_RESULTS_DIR  output directory (default results/)
#   JUMP_BUDGET_SCALE planner budget scale for the library build (default 1)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${JUMP_BUILD_DIR:-$root/build}"
results="${JUMP_RESULTS_DIR:-$root/results}"
library="${JUMP_LIBRARY_DIR:-$results/library-small}"
bin="$build_dir/bin"
py=/usr/bin/python3

"$root/scripts/install_deps.sh"
"$root/scripts/build.sh"
mkdir -p "$results"

# 1. The small library (paper III-E): every family plus the showcase tasks. Built once; resumable.
if [ ! -f "$library/index.yaml" ]; then
  echo "demo: building the small library into $library (niced; resumable)"
  if ! nice -n 10 "$bin/jump_planner" library --spec "$root/config/library/small.yaml" --out "$library" \
      --budget-scale "${JUMP_BUDGET_SCALE:-1}"; then
    echo "demo: library build failed; planning the two showcase tasks directly" >&2
    for preset in back_flip window_30cm; do
      nice -n 10 "$bin/jump_planner" plan --preset "$preset" --out "$results/plan-$preset" --id "$preset" ||
        echo "demo: no feasible plan for $preset" >&2
    done
  fi
fi

# 2. The two jumps, closed loop in MuJoCo, with pictures.
status=0
for preset in back_flip window_30cm; do
  echo "=== $preset ==="
  if [ -f "$library/index.yaml" ]; then
    args=(--library "$library" --preset "$preset")
  else
    traj="$(ls "$results/plan-$preset"/*.traj 2>/dev/null | head -n 1 || true)"
    if [ -z "$traj" ]; then
      echo "demo: no trajectory for $preset" >&2
      status=1
      continue
    fi
    args=(--trajectory "$traj")  # the task comes from the plan's record next to it
  fi
  if ! "$bin/sim_jump" "${args[@]}" --name "$preset" --render "$results" --json > "$results/${preset}_metrics.json"; then
    status=1
  fi
  "$py" - "$results/${preset}_metrics.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
keys = ["success", "landing_position_error_m", "landing_orientation_error_rad", "non_foot_contacts",
        "stood_after", "peak_torque_nm", "realtime_factor"]
for k in keys:
    print(f"  {k:31s} {m[k]}")
if not m["success"]:
    print(f"  why: {m['failure']}")
PY
  if [ -f "$results/${preset}_run.csv" ]; then
    "$py" "$root/scripts/plot_joints.py" "$results/${preset}_run.csv" "$results/${preset}_joints.png" \
      --title "$preset: planned vs simulated" --legs "FR,RR"
  fi
done
echo "demo: pictures in $results (*_strip.png snapshot strips, *_joints.png joint plots, *_metrics.json)"
exit $status
