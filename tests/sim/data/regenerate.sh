#!/usr/bin/env bash
# Re-plans the stored trajectories of tests/sim/data with the current planner (README.md lists what each is for).
# Usage: tests/sim/data/regenerate.sh [build_dir]   (default build/). Deterministic: same planner, same files.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
bin="${1:-$here/../../../build}/bin/jump_planner"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
plan() {  # plan ID ARGS...
  local id=$1
  shift
  "$bin" plan --threads 2 --out "$out" --id "$id" --json "$@" >/dev/null
  cp "$out/$id.traj" "$here/$id.traj"
  echo "$id"
}
rules=(--fitness-mode feasibility_rules --seed 1)
plan front_jump_0p4 --family front_jump --distance 0.4 "${rules[@]}" --budget 40000
plan rear_jump_0p3 --family rear_jump --distance -0.3 "${rules[@]}" --budget 60000
plan right_jump_0p3 --family right_jump --distance -0.3 "${rules[@]}" --budget 60000
plan yaw_spin_90deg --family yaw_spin --rotation 1.571 "${rules[@]}" --budget 60000
plan front_flip_0p2 --family front_flip --distance 0.2 "${rules[@]}" --budget 60000
plan front_flip_0p1 --family front_flip --distance 0.1 --seed 11991363638297197311 --budget 60000
plan back_flip --preset back_flip
plan desk_27cm --preset desk_27cm --seed 5
plan left_flip_over_27cm --preset left_flip_over_27cm --seed 2
plan window_30cm --preset window_30cm --seed 2
plan left_flip_ground --family left_flip --distance 0.6 --rotation -6.283185307179586 \
  --ground-obstacle 0.30,0.35,0.167 --seed 14491745517218903133 --budget 90000
plan front_jump_ground_straddle --family front_jump --distance 0.318 --ground-obstacle 0.244,0.28,0.117 \
  --seed 3310951655371883927 --budget 60000
plan left_jump_ground_straddle --family left_jump --distance 0.24 --ground-obstacle 0.19,0.23,0.083 \
  --seed 6815197348747909371 --budget 60000
plan front_jump_under_bar --family front_jump --distance 0.363 --aerial-obstacle 0.082,0.282,0.633 \
  --seed 13399840239307416588 --budget 60000
