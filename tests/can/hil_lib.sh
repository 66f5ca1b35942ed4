# Shell helpers of the CAN suites (sourced). Results go to $JUMP_RESULTS (the guest's second serial port, or
# a file natively) and to a copy in $JUMP_WORK; run_hil.sh checks the plan, every case and SUITE-DONE.
: "${JUMP_BIN:?}" "${JUMP_RESULTS:?}" "${JUMP_WORK:?}"
copy="$JUMP_WORK/results.copy"
: >"$copy"
failures=0
emit() {
  echo "$*" >>"$JUMP_RESULTS"
  echo "$*" >>"$copy"
  echo "$*"
}
plan() { emit "SUITE-PLAN $1"; }
pass() { emit "CASE $1 PASS${2:+ $2}"; }
fail() {
  failures=$((failures + 1))
  emit "CASE $1 FAIL $2"
}
log() { emit "LOG $*"; }
finish_suite() { emit "SUITE-DONE $failures"; }
# Runs a command with a timeout in seconds; output to $JUMP_WORK/<name>.out.
run_logged() {
  name="$1"
  shift
  timeout "$@" >"$JUMP_WORK/$name.out" 2>&1
}
# Lines of a file as LOG lines (last $2).
log_tail() { tail -n "${2:-15}" "$1" | while IFS= read -r line; do log "  $line"; done; }
# Waits up to 5 s for a pattern to appear in a file.
wait_for() {
  i=0
  while [ $i -lt 100 ]; do
    grep -q "$2" "$1" 2>/dev/null && return 0
    sleep 0.05
    i=$((i + 1))
  done
  return 1
}
