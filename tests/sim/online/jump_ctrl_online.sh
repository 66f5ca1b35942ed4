#!/usr/bin/env bash
# Online planning through the controller process, run INSIDE a private network namespace
# (tests/lcm/run_in_netns.sh makes it): with online_planning off (the test back end's default) a signed
# `jump_cmd jump --online` (and scripts/jump_cmd.py's) is refused, saying so; then on jump_ctrl --backend sim (online planning on by
# default) a 0.47 m front jump the library misses, planned on the worker from `jump_cmd --online`, passes the
# fast checks and the MuJoCo judge and lands within 5 cm of the target in the controller's own plant. Two runs
# of the library's 0.425 m entry stand as long before their jump as the online run planned: one idle, one
# beside the same planning and judging done by another process (sim_jump --online under SCHED_IDLE, as the
# worker). On a shared 2-core machine any work beside the loop costs it overruns, and the other users' load
# swings the counts by a factor of three between runs: the online run's median tick lateness must stay that
# of an idle loop, and its overruns within a loose bound of the control's (docs/library.md, "Online
# planning", has measured counts). Every process it starts is bounded (timeout, --duration) and stopped.
#   jump_ctrl_online.sh BIN_DIR LIBRARY_DIR WORK_DIR PYTHON TYPES_DIR
set -euo pipefail
bin="$1"; lib="$2"; work="$3"; py="$4"; types="$5"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
rm -rf "$work"
mkdir -p "$work"
chmod 700 "$work"
key="$work/key"
source "$root/tests/lcm/session_helpers.sh"
cmd=("$bin/jump_cmd" --key "$key")

expect 0 "$bin/jump_cmd" keygen "$key"
# A small planner budget keeps the test short (the shipped config: the planner config's budget).
sed 's/^online_planning_budget: .*/online_planning_budget: 30000/' "$root/config/controller/jump_ctrl.yaml" \
  > "$work/jump_ctrl.yaml"

# --- online planning off: refused ----------------------------------------------------------------------------
timeout 60 "$bin/jump_ctrl" --backend test --synthetic-library --realtime --duration 30 --stand-up --key "$key" \
  > "$work/off.out" 2>&1 &
pids+=($!)
expect 0 "${cmd[@]}" --timeout 6 wait --state BALANCE_STAND --standing
has "online_planning: false"
sleep 0.3
expect 0 "${cmd[@]}" arm 10
expect 3 "${cmd[@]}" jump front_jump --distance 0.25 --online
has "online planning is off"
expect 3 "$py" "$root/scripts/jump_cmd.py" --types "$types" --key "$key" jump front_jump --distance 0.25 --online
has "online planning is off"
kill "${pids[-1]}"; wait "${pids[-1]}" || true

# --- the sim back end --------------------------------------------------------------------------------------
session() {  # session NAME DISTANCE PAUSE [--online]: one jump on a fresh jump_ctrl, sent after the arm and
  local name="$1" distance="$2" pause="$3"; shift 3  # PAUSE (seconds to sleep, or `work`: the control's planning)
  timeout 150 "$bin/jump_ctrl" --backend sim --library "$lib" --allow-uncertified --realtime --stand-up \
    --key "$key" --process-config "$work/jump_ctrl.yaml" --duration 120 --exit-after-jumps 1 \
    --report "$work/$name.yaml" > "$work/$name.out" 2>&1 &
  local ctrl=$!
  pids+=($ctrl)
  expect 0 "${cmd[@]}" --timeout 20 wait --state BALANCE_STAND --standing
  sleep 0.5
  if [ "$pause" = work ]; then
    timeout 120 chrt -i 0 "$bin/sim_jump" --library "$lib" --family front_jump --distance 0.47 --online \
      --online-budget 30000 --json > "$work/control_work.json" 2> "$work/control_work.err" \
      || { cat "$work/control_work.err"; fail "the control's planning failed"; }
  else
    sleep "$pause"
  fi
  # Armed after the pause: on a loaded machine the pause can outlast the longest arm (30 s).
  expect 0 "${cmd[@]}" arm 30
  local start; start=$(date +%s%N)
  expect 0 "${cmd[@]}" --timeout 90 jump front_jump --distance "$distance" "$@"
  answer_ms=$(( ($(date +%s%N) - start) / 1000000 ))
  wait "$ctrl" || { cat "$work/$name.out"; fail "jump_ctrl ($name) did not end cleanly"; }
  cat "$work/$name.out" "$work/$name.yaml"
}
overruns() { sed -n 's/.*, overruns \([0-9]*\),.*/\1/p' "$work/$1.out"; }
lateness_p50() { sed -n 's|.*tick lateness p50/p99/max \([0-9.]*\)/.*|\1|p' "$work/$1.out"; }
landing_x() { sed -n 's/^final_base_pos_W: \[\([^,]*\),.*/\1/p' "$work/$1.yaml"; }

session online 0.47 0 --online
has "planning online"
has "entry online_"
has "MuJoCo judge landed"
plan_ms=$answer_ms
echo "jump_cmd --online to a played plan: $plan_ms ms"
session idle 0.425 "$(( plan_ms / 1000 )).$(printf '%03d' $(( plan_ms % 1000 )))"
has "entry front_jump_001"
session control 0.425 work
has "entry front_jump_001"
grep -q "^jumps_completed: 1" "$work/online.yaml" || fail "the online plan must land and complete"
grep -q "^plant_failed: false" "$work/online.yaml" || fail "the plant must not fail"
x="$(landing_x online)"
idle="$(overruns idle)"; control="$(overruns control)"; online="$(overruns online)"
echo "landing x $x m (target 0.47); loop overruns: $idle idle, $control beside the planning in another process," \
  "$online with the planning on the worker"
echo "median tick lateness: $(lateness_p50 idle) us idle, $(lateness_p50 online) us with the planning on the worker"
python3 - "$x" "$idle" "$control" "$online" "$(lateness_p50 online)" <<'PY'
import sys
x, idle, control, online = float(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
p50_us = float(sys.argv[5])
assert abs(x - 0.47) < 0.05, f"landed at x {x} m, target 0.47 m"
# The loop neither locks nor waits for the worker: its median tick starts on time (an idle loop's is 60-80 us
# here), and the worker costs it no more overruns than the same work from another process, within the
# machine's noise (a quiet control run counted 45 where its online run counted 446).
assert p50_us < 250, p50_us
assert online <= 3 * max(idle, control) + 500, (idle, control, online)
PY
