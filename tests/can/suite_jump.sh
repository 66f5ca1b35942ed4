# needs: test_can_jump jump_motor_emulator
# The jump over CAN (run by scripts/can/run_hil.sh in the qemu guest or natively): the controller drives 12
# emulated motors with the MuJoCo plant behind them through enable, stand, jump, land, disable.
. "$(dirname "$0")/hil_lib.sh"
plan 1
if run_logged jump 400 "$JUMP_BIN/test_can_jump"; then
  grep -E 'stood at|max_base_height|final_base_pos|final_body_up|plant_time|ticks:|replies|frames in|timeouts|non_foot' "$JUMP_WORK/jump.out" |
    while IFS= read -r line; do log "$line"; done
  pass controller_jump_over_can
else
  fail controller_jump_over_can "see below"
  log_tail "$JUMP_WORK/jump.out" 40
fi
finish_suite
