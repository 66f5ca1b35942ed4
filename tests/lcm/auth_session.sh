#!/usr/bin/env bash
# Authenticated commands end to end (docs/security.md), run INSIDE a private network namespace
# (run_in_netns.sh): key files with the wrong mode or format stop jump_ctrl from starting; a keyed jump_ctrl
# takes signed commands from jump_cmd and scripts/jump_cmd.py, refuses a jump without an arm, and while armed
# and standing refuses every one of >= 10 000 forged, replayed and stale commands from another process
# (forge_commands.py) and keeps standing; then a signed jump still works and ends the arm; without a key only
# damping is accepted. Every process it starts is bounded (--duration, timeouts) and stopped.
#   auth_session.sh BIN_DIR PYTHON TYPES_DIR WORK_DIR
set -euo pipefail
bin="$1"; py="$2"; types="$3"; work="$4"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
rm -rf "$work"
mkdir -p "$work"
chmod 700 "$work"
key="$work/key"; wrong="$work/wrong_key"
pycmd=("$py" "$root/scripts/jump_cmd.py" --types "$types")
source "$here/session_helpers.sh"

# --- key files ---------------------------------------------------------------------------------------------
expect 0 "$bin/jump_cmd" keygen "$key"
[ "$(stat -c %a "$key")" = 600 ] || fail "keygen must write mode 0600"
expect 0 "${pycmd[@]}" keygen "$wrong"
[ "$(stat -c %a "$wrong")" = 600 ] || fail "jump_cmd.py keygen must write mode 0600"
expect 1 "$bin/jump_cmd" keygen "$key"
has "File exists"
cp "$key" "$work/group_readable"; chmod 640 "$work/group_readable"
expect 1 timeout 20 "$bin/jump_ctrl" --backend test --synthetic-library --fast --duration 0.1 --key "$work/group_readable"
has "group or others"
printf '%063d' 0 > "$work/short"; chmod 600 "$work/short"
expect 1 timeout 20 "$bin/jump_ctrl" --backend test --synthetic-library --fast --duration 0.1 --key "$work/short"
has "64 hex"
expect 2 timeout 20 "$bin/jump_ctrl" --backend test --synthetic-library --fast --duration 0.1 --key "$key" --insecure
has "excludes"
expect 1 "$bin/jump_cmd" --key "$work/group_readable" status
has "group or others"

# --- a keyed controller ------------------------------------------------------------------------------------
timeout 120 "$bin/jump_ctrl" --backend test --synthetic-library --realtime --duration 100 --key "$key" \
  > "$work/jump_ctrl.out" 2>&1 &
ctrl=$!
pids+=($ctrl)
expect 0 "$bin/jump_cmd" --timeout 5 wait --state PASSIVE
has "command_auth: hmac-sha256"

# The attacker listens from now on: it captures the genuine commands below to replay them.
timeout 60 "$py" "$here/forge_commands.py" --types "$types" --key "$key" --wrong-key "$wrong" --go "$work/go" \
  --count 12000 --rate 2500 > "$work/flood.json" 2> "$work/flood.err" &
attacker=$!
pids+=($attacker)
sleep 0.5

expect 3 "$bin/jump_cmd" mode stand_up
has "missing MAC"
expect 3 "$bin/jump_cmd" --key "$wrong" mode stand_up
has "bad MAC"
expect 0 "$bin/jump_cmd" --key "$key" mode stand_up
expect 0 "${pycmd[@]}" --timeout 6 wait --state BALANCE_STAND --standing
sleep 0.3
expect 3 "${pycmd[@]}" --key "$key" jump front_jump --distance 0.2
has "not armed"
expect 3 "$bin/jump_cmd" --key "$key" arm 31
has "outside (0, 30"
expect 0 "$bin/jump_cmd" --key "$key" arm 30
# Armed and standing: a forged jump accepted now would jump, a forged stop would end the stand.
touch "$work/go"
start=$(date +%s%N)
wait "$attacker" || { cat "$work/flood.err"; fail "the attacker failed"; }
echo "flood took $(( ($(date +%s%N) - start) / 1000000 )) ms"
cat "$work/flood.json"
expect 0 "${pycmd[@]}" status
echo "$out" > "$work/after_flood.json"
"$py" - "$work/flood.json" "$work/after_flood.json" <<'PY'
import json, sys
f = json.load(open(sys.argv[1]))
s = json.load(open(sys.argv[2]))
assert f["total"] >= 10000, f["total"]
assert all(n > 0 for n in f["sent"].values()), f["sent"]
assert f["max_requests_accepted"] == 0 and s["requests_accepted"] == 0, "a forged jump was accepted"
assert f["max_jumps_completed"] == 0 and s["jumps_completed"] == 0
assert f["states"] == ["BALANCE_STAND"], f"the robot left the stand: {f['states']}"
assert f["not_standing"] == 0 and s["standing"], "the robot must keep standing"
assert s["fsm_state_name"] == "BALANCE_STAND", s
assert s["armed"], "only the genuine arm counts; no forged disarm, no forged stop"
# The fsm sequence stays that of the last genuine command (the arm): no forged command moved it.
assert f["fsm_command_sequences"] == [s["fsm_command_sequence"]], f["fsm_command_sequences"]
for r in ("missing MAC", "bad MAC", "timestamp outside window", "replayed"):
    assert f["reasons"][r] > 0, f"no '{r}' refusal in the sampled status: {f['reasons']}"
assert not f["other_refusals"], f["other_refusals"]
handled = s["auth_refused"] - 2  # the unsigned and the wrongly signed stand_up before the flood
print(f"flood: {f['total']} sent, {handled} handled and refused by the controller "
      f"({handled / f['total']:.1%}; LCM drops beyond the subscription queue), 0 accepted; last refusal reasons in {f['status_seen']} status messages: {f['reasons']}")
assert handled >= f["total"] // 4, "the controller must have seen a fair share of the flood"
PY

# --- genuine commands still work ---------------------------------------------------------------------------
expect 0 "${pycmd[@]}" --key "$key" jump front_jump --distance 0.2
expect 3 "$bin/jump_cmd" --key "$key" jump front_jump --distance 0.2
has "in progress"
expect 0 "$bin/jump_cmd" --timeout 8 wait --jumps 1 --standing --state BALANCE_STAND
has "armed: false"
has "disarm_reason: jump completed"
expect 3 "$bin/jump_cmd" --key "$key" jump front_jump --distance 0.2
has "not armed"
expect 0 "${pycmd[@]}" --key "$key" mode damping
expect 0 "$bin/jump_cmd" --key "$key" mode passive
expect 0 "$bin/jump_cmd" wait --state PASSIVE
kill -TERM "$ctrl"
wait "$ctrl" || fail "jump_ctrl must exit cleanly on SIGTERM"
grep -q "jumps 1" "$work/jump_ctrl.out" || { cat "$work/jump_ctrl.out"; fail "one jump"; }

# --- no key: damping only ----------------------------------------------------------------------------------
timeout 60 "$bin/jump_ctrl" --backend test --synthetic-library --realtime --duration 30 > "$work/nokey.out" 2>&1 &
ctrl=$!
pids+=($ctrl)
expect 0 "$bin/jump_cmd" --timeout 5 wait --state PASSIVE
has "command_auth: no key"
expect 3 "$bin/jump_cmd" mode stand_up
has "no key"
expect 3 "${pycmd[@]}" jump front_jump --distance 0.2
has "no key"
expect 0 "$bin/jump_cmd" mode damping
expect 0 "$bin/jump_cmd" wait --state DAMPING
kill -TERM "$ctrl"
wait "$ctrl" || fail "jump_ctrl (no key) must exit cleanly on SIGTERM"
grep -q "only damping is accepted" "$work/nokey.out" || fail "jump_ctrl must say it has no key"
echo "PASS: authenticated session"
