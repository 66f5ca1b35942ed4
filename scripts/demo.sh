#!/usr/bin/env bash
# The main job: install, build, build the small library if missing, run a back flip and a window jump in
# MuJoCo with the controller in the loop, print the metrics and write the pictures (results/). A library it
# builds is certified in MuJoCo first (sim_jump --certify, --refine for the entries that fail).
#   JUMP_LIBRARY_DIR  library to use/build (default results/library-small)
#   JUMP_RESULTS_DIR  output directory (default results/)
#   JUMP_BUDGET_SCALE planner budget scale for the library build (default 1)
#   JUMP_DEMO_PRESETS jumps to run (default "back_flip window_30cm")
#   JUMP_DEMO_SKIP_BUILD=1 skip install and build (binaries already in $JUMP_BUILD_DIR/bin)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${JUMP_BUILD_DIR:-$root/build}"
results="${JUMP_RESULTS_DIR:-$root/results}"
library="${JUMP_LIBRARY_DIR:-$results/library-small}"
bin="$build_dir/bin"
py=/usr/bin/python3

if [ "${JUMP_DEMO_SKIP_BUILD:-0}" != 1 ]; then
  "$root/scripts/install_deps.sh"
  "$root/scripts/build.sh"
fi
mkdir -p "$results"

# 1. The small library (paper III-E): every family plus the showcase tasks. Built once; resumable.
if [ ! -f "$library/index.yaml" ]; then
  echo "demo: building the small library into $library (niced; resumable)"
  nice -n 10 "$bin/jump_planner" library --spec "$root/config/library/small.yaml" --out "$library" \
    --budget-scale "${JUMP_BUDGET_SCALE:-1}" || echo "demo: the library build failed" >&2
fi
# Certification: every feasible entry run closed loop in MuJoCo, the result written into the index;
# the controller then prefers certified entries. Entries that fail are refined once (closed-loop patch).
if [ -f "$library/index.yaml" ] && ! grep -q "certification:" "$library/index.yaml"; then
  echo "demo: certifying the library in MuJoCo (sim_jump --certify, then --refine for the failures)"
  "$bin/sim_jump" --certify --library "$library" --threads 2 || true
  nice -n 10 "$bin/sim_jump" --refine --library "$library" --rollouts 30 --threads 2 || true
fi

# A preset the library has no feasible entry for is planned directly.
plan_directly() {
  local preset="$1" out="$results/plan-$1"
  if ! ls "$out"/*.traj > /dev/null 2>&1; then
    echo "demo: planning $preset directly (niced)" >&2
    # Restarts from seeds 1-3 (a search that ends infeasible under the margins often succeeds from another
    # start); the last one with --write-infeasible: a task the planner cannot solve is still shown in MuJoCo,
    # as the near-miss it is (its record says feasible: false).
    local seed
    for seed in 1 2 3; do
      local keep=()
      [ "$seed" = 3 ] && keep=(--write-infeasible)
      if nice -n 10 "$bin/jump_planner" plan --preset "$preset" --out "$out" --id "$preset" --seed "$seed" \
        --quiet "${keep[@]}" >&2; then
        break
      fi
      echo "demo: no feasible plan for $preset from seed $seed" >&2
    done
  fi
  ls "$out"/*.traj 2> /dev/null | head -n 1 || true
}

print_metrics() {
  "$py" - "$1" <<'PY'
import json, sys
try:
    m = json.load(open(sys.argv[1]))
except (OSError, ValueError):
    print("  (no metrics)")
    sys.exit(0)
keys = ["success", "landing_position_error_m", "landing_orientation_error_rad", "non_foot_contacts",
        "stood_after", "peak_torque_nm", "realtime_factor"]
for k in keys:
    print(f"  {k:31s} {m[k]}")
if not m["success"]:
    print(f"  why: {m['failure']}")
PY
}

# 2. The two jumps, closed loop in MuJoCo, with pictures. A jump that runs but fails is a result, shown
# as such; the demo fails only when a jump could not be run at all.
status=0
summary=()
presets="${JUMP_DEMO_PRESETS:-back_flip window_30cm}"
for preset in $presets; do
  echo "=== $preset ==="
  metrics="$results/${preset}_metrics.json"
  rm -f "$metrics"
  rc=3
  if [ -f "$library/index.yaml" ]; then
    rc=0
    # The demo shows the jump whether or not the entry is certified (the controller refuses uncertified
    # entries by default; `sim_jump --certify --library DIR` certifies them).
    "$bin/sim_jump" --library "$library" --preset "$preset" --allow-uncertified --name "$preset" \
      --render "$results" --json > "$metrics" || rc=$?
  fi
  if [ ! -s "$metrics" ]; then  # no usable library entry (exit 3 with nothing run) or no library
    traj="$(plan_directly "$preset")"
    if [ -n "$traj" ]; then
      rc=0
      # The task comes from the plan's record next to the trajectory.
      "$bin/sim_jump" --trajectory "$traj" --name "$preset" --render "$results" --json > "$metrics" || rc=$?
    fi
  fi
  if [ ! -s "$metrics" ]; then
    status=1
    summary+=("$preset: could not run")
  elif [ "$rc" -eq 0 ]; then
    summary+=("$preset: landed (success)")
  else
    summary+=("$preset: ran, did not meet the success criteria (see its metrics)")
  fi
  print_metrics "$metrics"
  if [ -f "$results/${preset}_run.csv" ]; then
    "$py" "$root/scripts/plot_joints.py" "$results/${preset}_run.csv" "$results/${preset}_joints.png" \
      --title "$preset: planned vs simulated" --legs "FR,RR"
  fi
done
echo "demo summary:"
printf '  %s\n' "${summary[@]}"
echo "demo: pictures in $results (*_strip.png snapshot strips, *_joints.png joint plots, *_metrics.json)"
exit $status
