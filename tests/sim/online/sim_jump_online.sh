#!/usr/bin/env bash
# sim_jump --online (docs/library.md, "Online planning"): a 0.47 m front jump between the library's 0.30 and
# 0.425 m entries. Without --online the selector's nearest entry (4.5 cm off, outside its accuracy) is played;
# with it the task is planned from the library's warm start, passes the fast checks and lands within 5 cm of
# the target in MuJoCo, nearer than the nearest entry.
#   sim_jump_online.sh BIN_DIR LIBRARY_DIR
set -euo pipefail
bin="$1"; lib="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
task=(--family front_jump --distance 0.47)

nearest="$("$bin/sim_jump" --library "$lib" "${task[@]}" --allow-uncertified --json)" || fail "the nearest entry must run"
echo "$nearest"

start=$(date +%s%N)
set +e
out="$("$bin/sim_jump" --library "$lib" "${task[@]}" --online --online-budget 30000 --threads 2 --json)"
rc=$?
set -e
echo "$out"
echo "sim_jump --online took $(( ($(date +%s%N) - start) / 1000000 )) ms"
[ "$rc" -eq 0 ] || fail "sim_jump --online exited $rc"
python3 - "$out" "$nearest" <<'PY'
import json, sys
m, nearest = json.loads(sys.argv[1]), json.loads(sys.argv[2])
o = m["online"]
assert o["passed_fast_checks"] and o["feasible"], o
assert o["warm_start_designs"] >= 2, o
assert m["success"], m
assert m["landing_position_error_m"] < 0.05, m["landing_position_error_m"]
assert m["landing_position_error_m"] < nearest["landing_position_error_m"], (m, nearest)
print(f"landed {m['landing_position_error_m']:.3f} m from the target (nearest entry "
      f"{nearest['landing_position_error_m']:.3f} m); planned in {o['seconds']:.2f} s, "
      f"{o['evaluations']} evaluations")
PY
