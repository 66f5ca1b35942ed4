#!/usr/bin/env bash
# jump_cmd refuses a bad command line before anything goes out, INSIDE a private network namespace
# (tests/lcm/run_in_netns.sh makes it): lcm-logger records every LCM message on the namespace's loopback while
# jump_cmd is given a mode with a hyphen (`stand-up`), a mode number, a family number, NaN and malformed
# numbers, a bad timeout even for a stop: each exits 2 and the log stays empty. Then a stop that does go out
# (no controller: exit 1, unconfirmed) shows the listener hears jump_cmd; and with a controller running,
# `status --json` and `wait --json` print JSON that python3 -m json.tool parses.
#   check_jump_cmd.sh BIN_DIR WORK_DIR
set -uo pipefail
bin="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"
failures=0
checks=0
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
expect() {
  local want="$1"; shift
  checks=$((checks + 1))
  out="$(timeout 20 "$@" 2>&1 < /dev/null)"
  local rc=$?
  echo "$ jump_cmd ${*:2} -> $rc: $(echo "$out" | head -1)"
  [ "$rc" -eq "$want" ] || fail "expected exit $want from: ${*##*/}"
}
# Starts lcm-logger into $1 and waits until it listens.
start_logger() {
  lcm-logger -f "$1" > "$1.out" 2>&1 &
  logger=$!
  pids+=("$logger")
  sleep 0.5
}
stop_logger() {
  sleep 0.3
  kill -INT "$logger" 2>/dev/null
  wait "$logger" 2>/dev/null
}

start_logger "$work/bad.lcmlog"
expect 2 "$bin/jump_cmd" mode stand-up
grep -q "unknown mode 'stand-up'" <<< "$out" || fail "the message must name the mode"
expect 2 "$bin/jump_cmd" mode 0
expect 2 "$bin/jump_cmd" mode 99
expect 2 "$bin/jump_cmd" mode Damping
expect 2 "$bin/jump_cmd" --timeout abc mode damping
expect 2 "$bin/jump_cmd" mode damping --seq 1.5
expect 2 "$bin/jump_cmd" arm 1e999
expect 2 "$bin/jump_cmd" jump 0
expect 2 "$bin/jump_cmd" jump front_jump --distance nan
expect 2 "$bin/jump_cmd" jump front_jump --distance 0.3m
expect 2 "$bin/jump_cmd" jump front_jump --ground-obstacle 0.1,0.2,inf
expect 2 "$bin/jump_cmd" jump back_flip --rotation 6.28
stop_logger
checks=$((checks + 1))
if [ -s "$work/bad.lcmlog" ]; then
  fail "jump_cmd published for a bad command line ($(wc -c < "$work/bad.lcmlog") bytes logged)"
else
  echo "ok: nothing published for the bad command lines"
fi

# The listener hears jump_cmd: a stop goes out without a controller (exit 1: not confirmed).
start_logger "$work/stop.lcmlog"
expect 1 "$bin/jump_cmd" mode damping
stop_logger
checks=$((checks + 1))
[ -s "$work/stop.lcmlog" ] || fail "the listener heard nothing of a stop that went out"

# status / wait --json against a running controller.
timeout 60 "$bin/jump_ctrl" --backend test --synthetic-library --realtime --duration 30 --insecure > "$work/ctrl.out" 2>&1 &
ctrl=$!
pids+=("$ctrl")
for cmd in "status --json" "wait --state PASSIVE --json"; do
  checks=$((checks + 1))
  # shellcheck disable=SC2086
  if timeout 20 "$bin/jump_cmd" --timeout 5 $cmd > "$work/status.json" 2> "$work/status.err" &&
     python3 -m json.tool "$work/status.json" > /dev/null; then
    echo "ok: jump_cmd $cmd is JSON"
  else
    fail "jump_cmd $cmd: $(cat "$work/status.json" "$work/status.err" | head -5)"
  fi
done
kill -TERM "$ctrl" 2>/dev/null; wait "$ctrl" 2>/dev/null
echo "$((checks - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
