# needs: test_can_guest jump_can_tool jump_motor_emulator
# The drivers suite (run by scripts/can/run_hil.sh in the qemu guest or natively, with vcan0..vcan4 up):
# every test of test_can_guest (socket, bus manager, faults, bridge, controller damping), then the codec and the
# emulator against can-utils as an independent peer.
. "$(dirname "$0")/hil_lib.sh"
B="$JUMP_BIN"
W="$JUMP_WORK"
VCAN_CONFIG="$(dirname "$0")/../../config/robot_interface/can_vcan.yaml"

gtests="$("$B/test_can_guest" --gtest_list_tests | awk '/^[^ ]/{suite=$1} /^  /{print suite $1}')"
n_gtests="$(echo "$gtests" | grep -c .)"
plan $((n_gtests + 8))
# A test binary that lists nothing (not built right, libraries missing) must not shrink the plan silently.
if [ "$n_gtests" -ge 10 ]; then pass test_can_guest_lists "$n_gtests tests"; else
  fail test_can_guest_lists "test_can_guest lists $n_gtests tests"; fi

# --- test_can_guest, one case per test ---------------------------------------------------------------------
for t in $gtests; do
  if run_logged gtest 120 "$B/test_can_guest" --gtest_filter="$t"; then
    pass "$t"
  else
    fail "$t" "see below"
    log_tail "$W/gtest.out" 25
  fi
done

# --- can-utils peer: frames sent with cansend decode as expected ----------------------------------------------
# Expected values worked out by hand from the documented layout and the mini_cheetah ranges.
expect_line() {  # name file pattern
  if grep -q "$3" "$2"; then return 0; fi
  fail "$1" "expected /$3/"
  log_tail "$2" 10
  return 1
}
"$B/jump_can_tool" --model mini_cheetah listen --interface vcan0 --count 6 --timeout 20 >"$W/listen.out" 2>&1 &
lp=$!
wait_for "$W/listen.out" "listening on vcan0"
cansend vcan0 000#01FFFF000FFF          # reply: motor 1, p max, v min, t max
cansend vcan0 000#020000FFF00018        # reply with 7th byte: motor 2, p min, v max, t min, vbus 0x18/5
cansend vcan0 003#FFFFFFFFFFFFFFFC      # enter motor mode for motor 3
cansend vcan0 002#0000000FFF000000      # command: p min, v min, kp max, kd min, t min
cansend vcan0 000#0102                  # 2 bytes: refused
cansend vcan0 20000040#0000000000000000 # error frame, class bus-off
wait $lp; lrc=$?
ok=1
[ "$lrc" -eq 0 ] || { fail cansend_decodes "listener exit $lrc"; log_tail "$W/listen.out"; ok=0; }
[ $ok -eq 1 ] && expect_line cansend_decodes "$W/listen.out" "reply motor=1 p=12.500000 v=-65.000000 t=18.000000$" || ok=0
[ $ok -eq 1 ] && expect_line cansend_decodes "$W/listen.out" "reply motor=2 p=-12.500000 v=65.000000 t=-18.000000 vbus=4.8" || ok=0
[ $ok -eq 1 ] && expect_line cansend_decodes "$W/listen.out" "special motor=3 enter_motor_mode" || ok=0
[ $ok -eq 1 ] && expect_line cansend_decodes "$W/listen.out" "command motor=2 p=-12.500000 v=-65.000000 kp=500.000000 kd=0.000000 t=-18.000000" || ok=0
[ $ok -eq 1 ] && expect_line cansend_decodes "$W/listen.out" "dlc=2 data=0102 refused wrong_length" || ok=0
[ $ok -eq 1 ] && expect_line cansend_decodes "$W/listen.out" "error bus-off" || ok=0
[ $ok -eq 1 ] && pass cansend_decodes

# --- can-utils peer: frames the driver sends read back right in candump ---------------------------------------
candump_check() {  # name expected-log-frame command...
  name="$1"; want="$2"; shift 2
  candump -L -n 1 -T 10000 vcan1 >"$W/$name.candump" 2>&1 &
  cp=$!
  sleep 0.3
  "$@" >"$W/$name.tool" 2>&1
  wait $cp
  if grep -q " vcan1 $want\$" "$W/$name.candump"; then pass "$name"; else
    fail "$name" "candump did not show $want"; log_tail "$W/$name.candump"; log_tail "$W/$name.tool"; fi
}
# p 0 -> 0x8000, v 0 -> 0x800, kp 0, kd 0, t 0 -> 0x800
candump_check candump_zero_command "002#8000800000000800" \
  "$B/jump_can_tool" --model mini_cheetah send --interface vcan1 --id 2
# p 12.5, v -65, kp 250 -> 0x800, kd 5 -> 0xFFF, t 18 -> 0xFFF
candump_check candump_command_fields "001#FFFF000800FFFFFF" \
  "$B/jump_can_tool" --model mini_cheetah send --interface vcan1 --id 1 --p 12.5 --v -65 --kp 250 --kd 5 --tau 18
candump_check candump_special_zero "003#FFFFFFFFFFFFFFFE" \
  "$B/jump_can_tool" special --interface vcan1 --id 3 --frame zero

# --- can-utils peer of the emulator: cansend speaks the driver side ---------------------------------------
"$B/jump_motor_emulator" --can-config "$VCAN_CONFIG" --plant rigid --duration 30 --bus-voltage 24 \
  >"$W/emulator.out" 2>&1 &
ep=$!
wait_for "$W/emulator.out" "serving"
candump -L -n 1 -T 10000 vcan2,000:7FF >"$W/emu_enter.candump" 2>&1 &
cp=$!
sleep 0.3
cansend vcan2 001#FFFFFFFFFFFFFFFC
wait $cp
# Reply of RR ab/ad (motor 1) at the stand: position code of p_motor = +1 * (0 - 0) = 0 -> 0x8000, v 0, t 0.
if grep -q " vcan2 000#0180008008" "$W/emu_enter.candump" && grep -q "#01800080080078\$" "$W/emu_enter.candump"; then
  pass emulator_answers_cansend
else
  fail emulator_answers_cansend "reply to enter-motor-mode"; log_tail "$W/emu_enter.candump"; log_tail "$W/emulator.out"
fi
# A command with kp on RR hip (motor 2) drives the joint: the next reply's torque code differs from zero torque.
candump -L -n 2 -T 10000 vcan2,000:7FF >"$W/emu_cmd.candump" 2>&1 &
cp=$!
sleep 0.3
cansend vcan2 002#FFFFFFFFFFFFFFFC
cansend vcan2 002#FFFF800A00000800      # p_des +12.5 (far), kp 0xA00 (312 Nm/rad), t 0: saturates at +24 Nm
wait $cp
if tail -1 "$W/emu_cmd.candump" | grep -q "000#02....\(...\)FFF78\$"; then
  pass emulator_impedance_law
else
  fail emulator_impedance_law "expected a saturated +24 Nm reply (torque code FFF)"; log_tail "$W/emu_cmd.candump"
fi
kill $ep 2>/dev/null; wait $ep 2>/dev/null
if grep -q "frames in" "$W/emulator.out"; then pass emulator_clean_exit; else
  fail emulator_clean_exit "no final statistics"; log_tail "$W/emulator.out"; fi
finish_suite
