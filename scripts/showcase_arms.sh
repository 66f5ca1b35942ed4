#!/usr/bin/env bash
# Which planner arm lands the showcases in MuJoCo: plans each showcase preset with L-SHADE + priority (the
# shipped default), jSO + priority and L-SHADE + flat penalty (the solver study's leaders) for seeds 1..N, plays
# every plan through the controller in the shipped judge, and prints one line per plan (docs/results.md).
#
# usage: scripts/showcase_arms.sh OUT_DIR [SEEDS]      # SEEDS default 3; two plans at a time
# env: JUMP_BUILD_DIR (default build/)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${JUMP_BUILD_DIR:-$root/build}/bin"
out="${1:-}"
seeds="${2:-3}"
[[ -n "$out" ]] || { sed -n '6,7p' "${BASH_SOURCE[0]}" >&2; exit 2; }
mkdir -p "$out"
jobs=()
for preset in back_flip window_30cm desk_27cm left_flip_over_27cm; do
  for arm in lshade:priority jso:priority lshade:flat_penalty; do
    for seed in $(seq 1 "$seeds"); do jobs+=("$preset ${arm%%:*} ${arm##*:} $seed"); done
  done
done
run_one() {  # preset solver mode seed
  local id="$1_$2_$3_s$4"
  "$bin/jump_planner" plan --preset "$1" --solver "$2" --fitness-mode "$3" --seed "$4" --threads 1 --out "$out" \
    --id "$id" --json > "$out/$id.plan.json" 2> "$out/$id.plan.log" || true
  if [[ -f "$out/$id.traj" ]]; then
    "$bin/sim_jump" --trajectory "$out/$id.traj" --preset "$1" --json > "$out/$id.sim.json" 2> "$out/$id.sim.log" || true
  fi
}
export -f run_one
export bin out
printf '%s\n' "${jobs[@]}" | xargs -P 2 -L 1 bash -c 'run_one $0 $1 $2 $3'
/usr/bin/python3 - "$out" <<'PY'
import glob, json, os, sys
out = sys.argv[1]
print("| plan | feasible | energy [J] | lands | landing error [m, rad] | non-foot contacts |")
print("|---|---|---|---|---|---|")
for f in sorted(glob.glob(os.path.join(out, "*.plan.json"))):
    plan_id = os.path.basename(f)[: -len(".plan.json")]
    p = json.load(open(f))
    sim = os.path.join(out, plan_id + ".sim.json")
    s = json.loads(open(sim).read().strip().splitlines()[-1]) if os.path.exists(sim) and os.path.getsize(sim) else None
    lands = "-" if s is None else ("yes" if s["success"] else "no")
    err = "-" if s is None else f"{s['landing_position_error_m']:.3f}, {s['landing_orientation_error_rad']:.3f}"
    nfc = "-" if s is None else str(s["non_foot_contacts"])
    print(f"| {plan_id} | {'yes' if p['feasible'] else 'no'} | {p['energy_j']:.1f} | {lands} | {err} | {nfc} |")
PY
