# needs: jump_motor_emulator jump_ctrl
# data: tests/sim/data/back_flip.traj tests/sim/data/window_30cm.traj tests/can/data/flip_library/index.yaml
# Planned jumps through the robot's own stack (run by scripts/can/run_hil.sh in the qemu guest or natively):
# the back flip and the 30 cm window jump of tests/sim/data, as a two-entry library, played by
#   1. `jump_ctrl --backend sim` (the MuJoCo judge of config/sim/mujoco.yaml behind the simulator's bridge), and
#   2. `jump_ctrl --backend can` against jump_motor_emulator (12 emulated motors on vcan0..vcan3, the IMU on
#      vcan4, the same MuJoCo plant and judge behind them, lock-step);
# both jump by themselves at the first standing tick (--jump-preset), so the two runs start the jump at the same
# robot time. Cases per jump: it lands on both back ends (touchdown detected, standing again and upright, every
# motor out of motor mode at the end), and the CAN landing agrees with the sim one within 2 cm and 2 deg.
. "$(dirname "$0")/hil_lib.sh"
B="$JUMP_BIN"
W="$JUMP_WORK"
root="$(cd "$(dirname "$0")/../.." && pwd)"
VCAN_CONFIG="$root/config/robot_interface/can_vcan.yaml"
TOL_POS_M=0.02
TOL_ATT_DEG=2
plan 4

lib="$W/flip_library"
mkdir -p "$lib"
cp "$root/tests/can/data/flip_library/index.yaml" "$root/tests/sim/data/back_flip.traj" \
  "$root/tests/sim/data/window_30cm.traj" "$lib/"

val() { sed -n "s/^$2: //p" "$1" | tr -d '[]"'; }
# Waits up to $2 s for process $1 to end (its exit code in $waited_rc); kills it (TERM, then KILL) after that.
wait_bounded() {
  i=0
  while kill -0 "$1" 2>/dev/null && [ $i -lt $(($2 * 10)) ]; do sleep 0.1; i=$((i + 1)); done
  if kill -0 "$1" 2>/dev/null; then
    log "process $1 still running after $2 s: stopped"
    kill "$1" 2>/dev/null; sleep 1; kill -9 "$1" 2>/dev/null
  fi
  wait "$1"; waited_rc=$?
}
# jump_ctrl with the flip library, self-commanded, bounded in robot time (--duration) and wall time (timeout).
ctrl() {  # name preset backend args...
  n="$1"; p="$2"; b="$3"; shift 3
  start=$(date +%s)
  timeout 400 "$B/jump_ctrl" --backend "$b" --library "$lib" --allow-uncertified --fast --stand-up \
    --jump-preset "$p" --exit-after-jumps 1 --duration 8 --lcm-url memq:// --report "$W/$n.$b.yaml" "$@" \
    >"$W/$n.$b.log" 2>&1
  rc=$?
  log "$n: jump_ctrl --backend $b exit $rc after $(( $(date +%s) - start )) s wall"
  return $rc
}
# A landing report passes: jumped once, touchdown detected, standing again, upright, no plant failure.
# Forbidden-contact onsets are logged, not judged here: they are the plan's (the stored window plan's rear feet
# brush the front legs in flight on the shipped judge, on either back end); the agreement case compares poses.
landed() {  # report
  [ "$(val "$1" jumps_completed)" = 1 ] && [ "$(val "$1" state)" = BALANCE_STAND ] &&
    [ "$(val "$1" plant_failed)" = false ] && [ "$(val "$1" touchdown_detected)" = true ] &&
    awk -v up="$(val "$1" final_body_up_z)" 'BEGIN { exit !(up > 0.97) }'
}
# Position distance (m) and attitude angle (deg) between the final poses of two reports. The guest's busybox
# awk has no math library: square root by Newton's iteration, the angle 2 asin(|vector part of qa^-1 qb|) by
# its series (argument at most 1/sqrt(2): the other half of the range through asin(s) = pi/2 - asin(|w|)).
pose_difference() {  # report_a report_b
  awk -v pa="$(val "$1" final_base_pos_W)" -v pb="$(val "$2" final_base_pos_W)" \
      -v qa="$(val "$1" final_base_quat_W)" -v qb="$(val "$2" final_base_quat_W)" '
    function root(x,  r, i) { if (x <= 0) return 0; r = x > 1 ? x : 1; for (i = 0; i < 60; i++) r = (r + x / r) / 2; return r }
    function arcsin(x,  t, s, n) { t = x; s = x; for (n = 1; n < 60; n++) { t *= x * x * (2 * n - 1) * (2 * n - 1) / ((2 * n) * (2 * n + 1)); s += t }; return s }
    BEGIN {
      pi = 3.141592653589793
      split(pa, a, ", "); split(pb, b, ", "); split(qa, p, ", "); split(qb, q, ", ")
      dx = a[1] - b[1]; dy = a[2] - b[2]; dz = a[3] - b[3]
      d = root(dx * dx + dy * dy + dz * dz)
      w = p[1] * q[1] + p[2] * q[2] + p[3] * q[3] + p[4] * q[4]; if (w < 0) w = -w; if (w > 1) w = 1
      v = root(1 - w * w)
      half = v <= w ? arcsin(v) : pi / 2 - arcsin(w)
      printf "%.4f %.3f\n", d, 2 * half * 180 / pi }'
}
summary() {  # report
  echo "pos_W [$(val "$1" final_base_pos_W)] quat_W [$(val "$1" final_base_quat_W)] up_z $(val "$1" final_body_up_z)" \
    "touchdown $(val "$1" touchdown_time_s) s (planned $(val "$1" planned_touchdown_time_s)) entry $(val "$1" selected_entry)" \
    "contact onsets $(val "$1" contact_onsets)"
}

flip() {  # name preset
  n="$1"; p="$2"
  ctrl "$n" "$p" sim; src=$?
  emu="$W/$n.emulator.yaml"
  "$B/jump_motor_emulator" --can-config "$VCAN_CONFIG" --plant mujoco --scene "$p" --exit-when-disabled \
    --duration 450 --report "$emu" >"$W/$n.emulator.log" 2>&1 &
  ep=$!
  wait_for "$W/$n.emulator.log" "serving" || sleep 5
  ctrl "$n" "$p" can --can-config "$VCAN_CONFIG"; crc=$?
  wait_bounded $ep 30; erc=$waited_rc
  sim="$W/$n.sim.yaml"
  can="$W/$n.can.yaml"
  # The CAN run's ground truth is the emulator's plant; its controller status is jump_ctrl's.
  cat "$emu" >>"$can" 2>/dev/null
  log "$n sim: $(summary "$sim")"
  log "$n can: $(summary "$can")"
  log "$n can: $(val "$emu" ticks) lock-step ticks, $(val "$emu" replies_sent) replies, timeouts $(val "$emu" timeouts), max height $(val "$emu" max_base_height_m) m"
  if [ $src -eq 0 ] && [ $crc -eq 0 ] && [ $erc -eq 0 ] && landed "$sim" && landed "$can" &&
     [ "$(val "$emu" all_exited)" = true ]; then
    pass "${n}_lands_on_sim_and_over_can"
  else
    fail "${n}_lands_on_sim_and_over_can" "jump_ctrl sim exit $src, can exit $crc, emulator exit $erc"
    log_tail "$W/$n.sim.log" 8
    log_tail "$W/$n.can.log" 12
    log_tail "$W/$n.emulator.log" 6
  fi
  set -- $(pose_difference "$sim" "$can")
  if [ -n "$2" ] && awk -v d="$1" -v a="$2" -v td="$TOL_POS_M" -v ta="$TOL_ATT_DEG" 'BEGIN { exit !(d <= td && a <= ta) }'; then
    pass "${n}_can_landing_agrees_with_sim" "position $1 m, attitude $2 deg"
  else
    fail "${n}_can_landing_agrees_with_sim" "position ${1:-?} m (<= $TOL_POS_M), attitude ${2:-?} deg (<= $TOL_ATT_DEG)"
  fi
}

flip back_flip back_flip
flip window_30cm window_30cm
finish_suite
