#!/bin/busybox sh
# /init of the CAN test guest (built by scripts/can/run_hil.sh; @BIN@ and @SUITE@ are filled in there).
# Loads the CAN modules, creates vcan0..vcan4, runs the suite, and reports its verdict through qemu's
# isa-debug-exit device (port 0xf4: 0 = every case passed, 1 = a failure).
/bin/busybox --install -s /bin
export PATH=/usr/sbin:/usr/bin:/sbin:/bin
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
results=/dev/ttyS1
verdict=1
finish() {
  printf "\\$(printf '%03o' "$verdict")" | dd of=/dev/port bs=1 seek=244 count=1 2>/dev/null
  poweroff -f
}
for m in $(cat /lib/modules/order); do
  if ! insmod "/lib/modules/$m.ko"; then
    echo "SUITE-PLAN 1" >"$results"
    echo "CASE guest_setup FAIL insmod $m" >"$results"
    finish
  fi
done
ip link set lo up
for i in 0 1 2 3 4; do
  if ! { ip link add dev "vcan$i" type vcan && ip link set "vcan$i" up; }; then
    echo "SUITE-PLAN 1" >"$results"
    echo "CASE guest_setup FAIL cannot create vcan$i" >"$results"
    finish
  fi
done
echo "guest: modules $(cat /lib/modules/order | tr '\n' ' '); vcan0..vcan4 up; $(nproc) cpu"
JUMP_BIN=@BIN@ JUMP_RESULTS=$results JUMP_WORK=/tmp sh @SUITE@
grep -q '^SUITE-DONE 0$' /tmp/results.copy 2>/dev/null && verdict=0
finish
