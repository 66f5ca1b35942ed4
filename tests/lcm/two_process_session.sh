#!/usr/bin/env bash
# Two-process LCM session, run INSIDE a private network namespace (run_in_netns.sh makes it): jump_ctrl on
# the test back end, driven by jump_cmd and scripts/jump_cmd.py through stand-up and a jump, with bad
# commands refused; lcm-logger records the session; lcm-logplayer replays it to the Python client, which
# decodes it; the Python client also decodes the log file directly.
#   two_process_session.sh BIN_DIR PYTHON TYPES_DIR WORK_DIR
set -euo pipefail
bin="$1"; py="$2"; types="$3"; work="$4"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
pycmd=("$py" "$root/scripts/jump_cmd.py" --types "$types")
mkdir -p "$work"
log="$work/session.lcmlog"
rm -f "$log"
source "$root/tests/lcm/session_helpers.sh"

lcm-logger -f "$log" > "$work/logger.out" 2>&1 &
pids+=($!)
"$bin/jump_ctrl" --backend test --synthetic-library --realtime --duration 60 --insecure > "$work/jump_ctrl.out" 2>&1 &
ctrl=$!
pids+=($ctrl)

expect 0 "$bin/jump_cmd" --timeout 5 wait --state PASSIVE
# Refused transitions and commands change nothing.
expect 3 "$bin/jump_cmd" mode balance_stand
expect 3 "${pycmd[@]}" jump front_jump --distance 0.2
grep -q "not armed" <<< "$out" || fail "jump while passive (and not armed) must be refused as not armed"
expect 3 "$bin/jump_cmd" arm 10
grep -q "arm refused in PASSIVE" <<< "$out" || fail "no arm while passive"
# Stand up (C++ client), wait for the standing check (Python client).
expect 0 "$bin/jump_cmd" mode stand_up
expect 0 "${pycmd[@]}" --timeout 6 wait --state BALANCE_STAND --standing
sleep 0.3
# Armed for the rest of the session: the bad jumps below reach the controller's own checks.
expect 0 "${pycmd[@]}" arm 30
# Bad jumps: out of range (C++), NaN, unknown family, stale sequence (Python: it sends what it is given, so the
# controller's own checks are exercised). jump_cmd refuses NaN and a family number itself, as bad usage (exit
# 2, nothing sent: tests/cli); the controller refuses with exit 3.
expect 3 "$bin/jump_cmd" jump front_jump --distance 2.0
grep -q "distance" <<< "$out" || fail "out-of-range refusal must name the distance"
expect 2 "$bin/jump_cmd" jump front_jump --distance nan
grep -q "finite" <<< "$out" || fail "jump_cmd must refuse NaN as not finite"
expect 3 "${pycmd[@]}" jump front_jump --distance nan
grep -q "finite" <<< "$out" || fail "NaN refusal must say finite"
expect 2 "$bin/jump_cmd" jump 17
grep -q "unknown family" <<< "$out" || fail "jump_cmd must refuse a family number"
expect 3 "${pycmd[@]}" jump 17
grep -q "unknown family" <<< "$out" || fail "unknown family refusal"
expect 3 "${pycmd[@]}" jump front_jump --distance 0.2 --seq 1
grep -q "stale or repeated" <<< "$out" || fail "stale sequence refusal"
# A flood of 5000 malformed jump commands: LCM keeps at most the queue capacity, the process handles a few
# per tick, all are refused, the robot keeps standing and the loop keeps running.
expect 0 "${pycmd[@]}" --timeout 1.5 flood --count 5000
"$py" - "$out" <<'PY'
import json, sys
r = json.loads(sys.argv[1].strip().splitlines()[-1])
assert r["accepted"] == 0, r
assert 0 < r["handled"] < r["sent"], r
assert r["refused"] == r["handled"], r
assert r["state"] == "BALANCE_STAND", r
assert r["ticks_advanced"] > 1.0, r
print("flood:", r)
PY
# The jump (Python client), then a second request in flight (C++ client) is refused.
expect 0 "${pycmd[@]}" jump front_jump --distance 0.2
expect 3 "$bin/jump_cmd" jump front_jump --distance 0.2
grep -q "in progress" <<< "$out" || fail "request in flight must be refused"
expect 0 "$bin/jump_cmd" --timeout 8 wait --jumps 1 --standing --state BALANCE_STAND
grep -q "disarm_reason: jump completed" <<< "$out" || fail "each jump ends the arm"
grep -q "touchdown_detected: true" <<< "$out" || fail "touchdown must be detected from the legs"
grep -q "selected_entry: synthetic_front_" <<< "$out" || fail "selected entry reported"
# E-stop from the shell, then leave it through passive.
expect 0 "$bin/jump_cmd" mode damping
expect 0 "${pycmd[@]}" wait --state DAMPING
expect 3 "$bin/jump_cmd" mode stand_up
expect 0 "$bin/jump_cmd" mode passive
expect 0 "$bin/jump_cmd" wait --state PASSIVE
expect 0 "${pycmd[@]}" status

kill -TERM "$ctrl"
wait "$ctrl" || fail "jump_ctrl must exit cleanly on SIGTERM"
cat "$work/jump_ctrl.out"
# No controller, so no status: jump_cmd still sends a stop (and says it is unconfirmed); nothing else goes out.
expect 1 "$bin/jump_cmd" mode damping
grep -q "sent mode damping without a status from jump_ctrl: not confirmed" <<< "$out" || fail "the e-stop must go out"
expect 1 "$bin/jump_cmd" mode stand_up
grep -q "no status from jump_ctrl" <<< "$out" || fail "only stops go out without a status"
sleep 0.3
cleanup
wait 2>/dev/null || true
pids=()
[ -s "$log" ] || fail "lcm-logger wrote nothing"

# Replay the recorded status to the Python client.
"${pycmd[@]}" listen --seconds 4 > "$work/replay.json" &
listener=$!
sleep 0.5
lcm-logplayer -s 4 -e 'jump_status' "$log"
wait "$listener" || fail "the Python client received nothing from lcm-logplayer"
cat "$work/replay.json"
"$py" - "$work/replay.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
states = r["states"]
for s in ("PASSIVE", "STAND_UP", "BALANCE_STAND", "JUMP", "DAMPING"):
    assert s in states, f"replay lacks state {s}: {states}"
assert r["last_status"]["jumps_completed"] == 1, r["last_status"]
assert r["received"] > 20, r["received"]
print("replay decoded:", r["received"], "status messages, states", states)
PY

# Decode the log file itself: every channel the controller publishes is there and decodes.
"${pycmd[@]}" decode-log "$log" > "$work/log.json"
"$py" - "$work/log.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
ev = r["events"]
for ch in ("jump_status", "leg_control_data", "leg_control_command", "state_estimator", "fsm_command", "jump_command"):
    assert ev.get(ch, 0) > 0, f"log lacks {ch}: {ev}"
for st in ("blend", "stance", "flight", "landing", "settle"):
    assert st in r["stages"], f"log lacks jump stage {st}: {r['stages']}"
print("log decoded:", ev)
PY
echo "PASS: two-process session"
