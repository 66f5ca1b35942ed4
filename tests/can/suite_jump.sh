# needs: test_can_jump jump_motor_emulator jump_ctrl jump_cmd
# The jump over CAN (run by scripts/can/run_hil.sh in the qemu guest or natively): 12 emulated motors with the
# MuJoCo plant behind them (jump_motor_emulator) driven through enable, stand, jump, land, disable
#   1. by jump::fsm::JumpController in-process over the CAN bridge (test_can_jump);
#   2. by the controller process, `jump_ctrl --backend can`, commanded with jump_cmd over LCM (multicast on the
#      guest's loopback; natively the harness's private network namespace).
. "$(dirname "$0")/hil_lib.sh"
B="$JUMP_BIN"
W="$JUMP_WORK"
VCAN_CONFIG="$(dirname "$0")/../../config/robot_interface/can_vcan.yaml"
plan 2

# --- 1. in-process controller --------------------------------------------------------------------------------
if run_logged jump 400 "$B/test_can_jump"; then
  grep -E 'stood at|max_base_height|final_base_pos|final_body_up|plant_time|ticks:|replies|frames in|timeouts|non_foot' \
    "$W/jump.out" | while IFS= read -r line; do log "$line"; done
  pass controller_jump_over_can
else
  fail controller_jump_over_can "see below"
  log_tail "$W/jump.out" 40
fi

# --- 2. jump_ctrl --backend can + jump_cmd -----------------------------------------------------------------
ip link set lo multicast on 2>/dev/null
ip route add 224.0.0.0/4 dev lo 2>/dev/null
report="$W/jump_ctrl_emulator.yaml"
"$B/jump_motor_emulator" --can-config "$VCAN_CONFIG" --plant mujoco --exit-when-disabled --duration 500 \
  --report "$report" >"$W/jump_ctrl_emulator.log" 2>&1 &
ep=$!
wait_for "$W/jump_ctrl_emulator.log" "serving" || sleep 5
# --insecure: unsigned commands (this suite tests the CAN path; tests/lcm/auth_session.sh the authentication).
"$B/jump_ctrl" --backend can --can-config "$VCAN_CONFIG" --synthetic-library --allow-uncertified --fast --exit-after-jumps 1 \
  --duration 15 --insecure >"$W/jump_ctrl.log" 2>&1 &
cp=$!
step_ok=1
cmd() {  # name args...
  n="$1"; shift
  kill -0 $cp 2>/dev/null || { log "jump_ctrl is gone before $n"; step_ok=0; return; }
  if timeout 150 "$B/jump_cmd" --timeout 120 "$@" >>"$W/jump_cmd.log" 2>&1; then log "jump_cmd $*: ok"; else
    log "jump_cmd $* failed"; step_ok=0; fi
}
cmd enable_stand mode stand_up
[ $step_ok -eq 1 ] && cmd stood wait --state BALANCE_STAND --standing
[ $step_ok -eq 1 ] && cmd armed arm 30  # a jump is accepted only while armed
# The stand check wants the robot still for a moment after BALANCE_STAND: retry a refused jump (bounded).
if [ $step_ok -eq 1 ]; then
  tries=0
  until timeout 150 "$B/jump_cmd" --timeout 120 jump front_jump --distance 0.2 >>"$W/jump_cmd.log" 2>&1; do
    tries=$((tries + 1))
    kill -0 $cp 2>/dev/null || { log "jump_ctrl is gone"; step_ok=0; break; }
    [ $tries -lt 20 ] || { log "jump_cmd jump refused $tries times"; step_ok=0; break; }
    sleep 0.5
  done
  [ $step_ok -eq 1 ] && log "jump_cmd jump front_jump --distance 0.2: accepted after $tries refusal(s)"
fi
[ $step_ok -eq 1 ] && cmd landed wait --jumps 1
if [ $step_ok -ne 1 ]; then  # do not wait out the run limits of processes that lost their peer
  kill $cp 2>/dev/null
  kill $ep 2>/dev/null
fi
wait $cp; crc=$?
wait $ep; erc=$?
val() { sed -n "s/^$1: //p" "$report" | tr -d '[]'; }
if [ $step_ok -eq 1 ] && [ $crc -eq 0 ] && [ $erc -eq 0 ] && [ -s "$report" ]; then
  for k in ticks plant_time_s all_exited plant_failed max_base_height_m final_base_pos_W final_body_up_z non_foot_contacts; do
    log "emulator $k: $(val $k)"
  done
  grep -E 'stopped after|fault' "$W/jump_ctrl.log" | while IFS= read -r line; do log "$line"; done
  grep -E 'selected_entry|touchdown' "$W/jump_cmd.log" | tail -3 | while IFS= read -r line; do log "jump_cmd status:$line"; done
  x="$(val final_base_pos_W | cut -d, -f1)"
  if [ "$(val all_exited)" = true ] && [ "$(val plant_failed)" = false ] && [ "$(val non_foot_contacts)" = 0 ] &&
     grep -q "state BALANCE_STAND, jumps 1" "$W/jump_ctrl.log" &&
     awk -v h="$(val max_base_height_m)" -v up="$(val final_body_up_z)" -v x="$x" \
       'BEGIN { exit !(h > 0.33 && up > 0.97 && x > 0.03 && x < 0.35) }'; then
    pass jump_ctrl_backend_can
  else
    fail jump_ctrl_backend_can "landing or disable not as expected"
    log_tail "$W/jump_ctrl.log" 20
  fi
else
  fail jump_ctrl_backend_can "commands ok $step_ok, jump_ctrl exit $crc, emulator exit $erc"
  log_tail "$W/jump_cmd.log" 10
  log_tail "$W/jump_ctrl.log" 20
  log_tail "$W/jump_ctrl_emulator.log" 10
fi
finish_suite
