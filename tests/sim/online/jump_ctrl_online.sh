#!/usr/bin/env bash
# Online planning through the controller process, run INSIDE a private network namespace
# (tests/lcm/run_in_netns.sh makes it): with online_planning off (the test back end's default) a signed
# `jump_cmd jump --online` (and scripts/jump_cmd.py's) is refused, saying so; then on jump_ctrl --backend sim (online planning on by
# default) a 0.47 m front jump the library misses, planned on the worker from `jump_cmd --online`, passes the
# fast checks and the MuJoCo judge and lands within 5 cm of the target in the controller's own plant. Two runs
# of the library's 0.425 m entry stand as long before their jump as the online run planned: one idle, one
# beside the same planning and judging done by another process (sim_jump --online at the worker's
# scheduling). The loop must keep its deadline while the worker plans: when the process may use SCHED_FIFO (a
# probe of sched_setscheduler), every session runs with the robot's real-time setup (--rt-priority 80, the
# last CPU, --mlockall; the worker, then at SCHED_OTHER nice 10 so that it plans on a busy machine too, and
# the other process on the other CPUs) and the online session's overruns
# may exceed the idle one's by at most 3 per 1000 ticks (at least 15), its median tick lateness by at most
# 10 us, its ticks' own work (p99) at most 1.5 times the idle one's or 500 us (docs/library.md, "Online planning", has
# the measured counts). Without SCHED_FIFO the sessions run at default scheduling, where the other users of a
# shared machine swing the counts threefold: only a loose bound is checked, and the test says so. For
# measurements: JUMP_ONLINE_SETUP=default forces that, JUMP_ONLINE_RT_OPTS replaces the real-time options.
# Every process it starts is bounded (timeout, --duration) and stopped.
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

# --- the sim back end ---------------------------------------------------------------------------------------
# The real-time setup when this process may use it: the loop on the last CPU, other work off it.
ncpu="$(nproc)"
rt_opts=()
off_loop_cpu=()
worker_sched=(chrt -i 0)  # the other process plans as the worker does (docs/library.md, "Online planning")
setup="${JUMP_ONLINE_SETUP:-rt}"
if [ "$setup" = rt ] && ! chrt -f 1 true 2>/dev/null; then
  echo "SKIP the strict overrun check: sched_setscheduler(SCHED_FIFO) is not permitted here (needs root or" \
    "CAP_SYS_NICE, and real-time runtime for this cgroup); the sessions run at default scheduling"
  setup=default
fi
if [ "$setup" = rt ]; then
  read -r -a rt_opts <<< "${JUMP_ONLINE_RT_OPTS:---rt-priority 80 --cpu $(( ncpu - 1 )) --mlockall}"
  worker_sched=(nice -n 10)
  [ "$ncpu" -gt 1 ] && off_loop_cpu=(taskset -c "0-$(( ncpu - 2 ))")
fi
echo "sessions: ${rt_opts[*]:-default scheduling}"
session() {  # session NAME DISTANCE PAUSE [--online]: one jump on a fresh jump_ctrl, sent after the arm and
  local name="$1" distance="$2" pause="$3"; shift 3  # PAUSE (seconds to sleep, or `work`: the control's planning)
  timeout 150 "$bin/jump_ctrl" --backend sim --library "$lib" --allow-uncertified --realtime --stand-up \
    --key "$key" --process-config "$work/jump_ctrl.yaml" --duration 120 --exit-after-jumps 1 \
    --report "$work/$name.yaml" "${rt_opts[@]}" > "$work/$name.out" 2>&1 &
  local ctrl=$!
  pids+=($ctrl)
  expect 0 "${cmd[@]}" --timeout 20 wait --state BALANCE_STAND --standing
  # Where each thread runs (the loop, the worker): class, priority, nice, allowed CPUs.
  local proc; proc="$(pgrep -P "$ctrl" -x jump_ctrl)"  # $ctrl is timeout's pid
  ps -L -o tid=,cls=,rtprio=,ni= -p "$proc" | while read -r tid cls rtprio ni; do
    echo "thread $tid: class $cls, priority $rtprio, nice $ni," \
      "CPUs $(sed -n 's/^Cpus_allowed_list:\s*//p' "/proc/$proc/task/$tid/status" 2>/dev/null)"
  done
  sleep 0.5
  if [ "$pause" = work ]; then
    timeout 120 "${off_loop_cpu[@]}" "${worker_sched[@]}" "$bin/sim_jump" --library "$lib" --family front_jump --distance 0.47 --online \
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
loop_usage() { sed -n 's/^jump_ctrl: loop thread: //p' "$work/$1.out"; }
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
for name in idle control online; do echo "loop thread ($name): $(loop_usage "$name")"; done
work_p99() { sed -n 's|^jump_ctrl: loop thread: tick work p50/p99/max [0-9.]*/\([0-9.]*\)/.*|\1|p' "$work/$1.out"; }
ticks() { sed -n 's/.*stopped after \([0-9]*\) ticks.*/\1/p' "$work/$1.out"; }
python3 - "$setup" "$x" "$idle" "$control" "$online" "$(lateness_p50 idle)" "$(lateness_p50 online)" \
  "$(work_p99 idle)" "$(work_p99 online)" "$(ticks online)" <<'PY'
import sys
setup = sys.argv[1]
x, idle, control, online = float(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
idle_p50_us, online_p50_us, idle_work_p99_us, online_work_p99_us = map(float, sys.argv[6:10])
online_ticks = int(sys.argv[10])
assert abs(x - 0.47) < 0.05, f"landed at x {x} m, target 0.47 m"
if setup == "rt":
    # SCHED_FIFO preempts the SCHED_OTHER worker at once and the worker runs off the loop's CPU: the loop keeps
    # the idle loop's deadline, its median wake-up and its own tick's cost. The overruns left are wake-ups
    # 1-2 ms late that no scheduling inside a VM prevents: idle sessions alone count up to 4 per 1000 ticks,
    # and the online session's rate minus the idle one's ranged -3.9 to +1.5 per 1000 ticks over 25 runs
    # (docs/library.md, "Online planning"): a slack of 3 per 1000 ticks, at least 15.
    slack = max(15, 3 * online_ticks // 1000)
    assert online <= idle + slack, ("online overruns above the idle loop's + slack", idle, online, slack)
    assert online_p50_us <= idle_p50_us + 10, ("median tick lateness above the idle loop's", idle_p50_us, online_p50_us)
    # The tick's own work may slow while the worker plans on the other vCPU (shared core and memory: p99 112 ->
    # 181 us beside two busy threads), but must keep half the 1 ms period free.
    assert online_work_p99_us <= max(1.5 * idle_work_p99_us, 500), ("the tick's own work slowed", idle_work_p99_us, online_work_p99_us)
else:
    # Default scheduling on a shared machine: the counts swing threefold between runs (docs/library.md).
    assert online_p50_us < 250, online_p50_us
    assert online <= 3 * max(idle, control) + 500, (idle, control, online)
    print("strict overrun check not run (default scheduling)")
PY
