#!/usr/bin/env bash
# Tick latency of jump_ctrl's real-time loop under load, with and without the real-time options
# (docs/controller.md, "Real time"). For each load (none, stress-ng CPU, stress-ng memory) and each setup
# (default scheduling; SCHED_FIFO 80 + CPU 1 + mlockall) it runs
#   jump_ctrl --backend test --synthetic-library --stand-up --realtime --duration SECONDS
# (1 kHz: 10 s = 10 000 ticks) and prints a Markdown row: the loop's wake-up lateness (tick start - its deadline)
# median, p99 and max, and overruns per 10 000 ticks, from jump_ctrl's own statistics (its last stderr line; the
# same figures are in jump_status). Runs inside a private network namespace (LCM traffic stays in it), needs
# root (or CAP_SYS_NICE + CAP_IPC_LOCK) for the real-time options and Debian's stress-ng. Bounded: every
# process has a timeout and is stopped by its PID before the next run and at exit.
#   scripts/rt_latency.sh [BIN_DIR] [SECONDS]     (defaults: build/bin, 10)
# Run it niced like everything else on a shared machine: `nice -n 19 bash scripts/rt_latency.sh` (stress-ng and
# jump_ctrl then share the niceness; SCHED_FIFO is above every nice level).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ "${JUMP_RT_LATENCY_IN_NETNS:-0}" != 1 ]; then
  exec env JUMP_RT_LATENCY_IN_NETNS=1 unshare -n -- bash -c \
    'ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo && exec "$@"' \
    netns bash "$0" "$@"
fi
bin="$(cd "${1:-$root/build/bin}" && pwd)"
seconds="${2:-10}"
[[ "$seconds" =~ ^[0-9]+$ ]] && [ "$seconds" -ge 1 ] && [ "$seconds" -le 600 ] || { echo "rt_latency.sh: SECONDS must be 1-600" >&2; exit 2; }
command -v stress-ng >/dev/null || { echo "rt_latency.sh: stress-ng not found (apt-get install stress-ng)" >&2; exit 1; }
[ -x "$bin/jump_ctrl" ] || { echo "rt_latency.sh: no $bin/jump_ctrl (scripts/build.sh)" >&2; exit 1; }
ncpu="$(nproc)"
rt_cpu=$((ncpu > 1 ? 1 : 0))
work="$(mktemp -d)"
load_pid=""
stop_load() {
  if [ -n "$load_pid" ]; then kill "$load_pid" 2>/dev/null || true; wait "$load_pid" 2>/dev/null || true; load_pid=""; fi
}
trap 'stop_load; rm -rf "$work"' EXIT

start_load() {  # start_load NAME: stress-ng in the background for the run's length (+5 s), or nothing
  local t=$((seconds + 5))
  case "$1" in
    none) return ;;
    cpu) stress-ng --cpu "$ncpu" --cpu-method matrixprod --timeout "${t}s" --quiet & ;;
    memory) stress-ng --vm "$ncpu" --vm-bytes 256M --vm-keep --timeout "${t}s" --quiet & ;;
  esac
  load_pid=$!
  sleep 1  # the workers are running
}

echo "| load | setup | ticks | lateness median (us) | p99 (us) | max (us) | overruns / 10 000 ticks |"
echo "|---|---|---:|---:|---:|---:|---:|"
for load in none cpu memory; do
  for setup in default rt; do
    opts=()
    [ "$setup" = rt ] && opts=(--rt-priority 80 --cpu "$rt_cpu" --mlockall)
    start_load "$load"
    log="$work/$load-$setup.err"
    if ! timeout $((seconds + 30)) "$bin/jump_ctrl" --backend test --synthetic-library --stand-up --realtime \
        --duration "$seconds" "${opts[@]}" > /dev/null 2> "$log"; then
      stop_load
      echo "rt_latency.sh: jump_ctrl failed ($load, $setup):" >&2; cat "$log" >&2; exit 1
    fi
    stop_load
    # jump_ctrl: stopped after N ticks (T s), state S, jumps J, overruns O, tick lateness p50/p99/max a/b/c us
    line="$(grep 'stopped after' "$log" | tail -1)"
    ticks="$(sed -E 's/.*stopped after ([0-9]+) ticks.*/\1/' <<<"$line")"
    overruns="$(sed -E 's/.*overruns ([0-9]+),.*/\1/' <<<"$line")"
    read -r p50 p99 max < <(sed -E 's/.*p50\/p99\/max ([0-9.e+-]+)\/([0-9.e+-]+)\/([0-9.e+-]+) us.*/\1 \2 \3/' <<<"$line")
    label="default scheduling"
    [ "$setup" = rt ] && label="SCHED_FIFO 80, CPU $rt_cpu, mlockall"
    printf '| %s | %s | %s | %.0f | %.0f | %.0f | %.1f |\n' "$load" "$label" "$ticks" "$p50" "$p99" "$max" \
      "$(awk -v o="$overruns" -v n="$ticks" 'BEGIN { printf "%.1f", o * 10000 / n }')"
  done
done
