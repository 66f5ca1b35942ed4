# Helpers of the LCM session scripts (sourced): every started process's pid goes into `pids` and is killed at
# exit; `expect RC COMMAND...` runs COMMAND, prints its output, fails unless it exits with RC (the output stays
# in $out); `has TEXT` fails unless $out holds TEXT.
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
expect() {
  local want="$1"; shift
  set +e; out="$("$@" 2>&1)"; rc=$?; set -e
  echo "$ ${*##*/} -> $rc"; echo "$out" | sed 's/^/    /'
  [ "$rc" -eq "$want" ] || fail "expected exit $want from: $*"
}
has() { grep -q -- "$1" <<< "$out" || fail "expected '$1' in the output above"; }
