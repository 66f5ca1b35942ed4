#!/usr/bin/env bash
# Every --json output is one JSON document that python3 -m json.tool parses, a NaN included (it is written as
# null; README "Command line"), and a NaN on the command line is refused (exit 2) with nothing on stdout.
# Small runs only (tiny budgets, one short MuJoCo run each): a few seconds.
#   check_json.sh BIN_DIR SIM_TEST_DATA WORK_DIR
set -uo pipefail
bin="$1"; data="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
failures=0
checks=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
# json NAME RCS COMMAND...: runs COMMAND with stdout to NAME.json; its exit code must be one of RCS
# (comma-separated) and its stdout must parse with python3 -m json.tool.
json() {
  local name="$1" rcs="$2"; shift 2
  checks=$((checks + 1))
  timeout 120 "$@" > "$work/$name.json" 2> "$work/$name.err" < /dev/null
  local rc=$?
  if [[ ",$rcs," != *",$rc,"* ]]; then
    fail "$name: exit $rc, expected one of $rcs: ${*##*/}"; sed 's/^/    /' "$work/$name.err" | tail -5 >&2
  fi
  if ! python3 -m json.tool "$work/$name.json" > /dev/null 2> "$work/$name.jsonerr"; then
    fail "$name: stdout is not JSON: $(head -c 300 "$work/$name.json") ($(cat "$work/$name.jsonerr"))"
  else
    echo "ok: $name ($(wc -c < "$work/$name.json") bytes of JSON, exit $rc)"
  fi
}
# refused NAME COMMAND...: a NaN on the command line is bad usage: exit 2 and nothing on stdout.
refused() {
  local name="$1"; shift
  checks=$((checks + 1))
  timeout 20 "$@" > "$work/$name.out" 2> "$work/$name.err" < /dev/null
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit $rc, expected 2: ${*##*/}"
  [ ! -s "$work/$name.out" ] || fail "$name: wrote to stdout: $(head -c 200 "$work/$name.out")"
}
# field NAME PYTHON_EXPR: the expression over `j` (the parsed output) holds.
field() {
  checks=$((checks + 1))
  python3 - "$work/$1.json" "$2" <<'PY' || fail "$1: $2 does not hold"
import json, sys
j = json.load(open(sys.argv[1]))
sys.exit(0 if eval(sys.argv[2]) else 1)
PY
}

# jump_planner plan: a feasible-or-not tiny plan, and an impossible one (3 m: infeasible, exit 3).
json plan "0,3" "$bin/jump_planner" plan --family front_jump --distance 0.3 --budget 60 --threads 1 --quiet --json \
  --out "$work/plan" --id 'q"uote\back' --write-infeasible
field plan 'j["id"] == "q\"uote\\back" and len(j["design"]) > 0'
json plan_infeasible "3" "$bin/jump_planner" plan --family front_jump --distance 3 --budget 40 --threads 1 --quiet \
  --json --out "$work/plan"
field plan_infeasible 'j["feasible"] is False and j["seconds_to_first_feasible"] is None'
refused plan_nan "$bin/jump_planner" plan --family front_jump --distance nan --json --out "$work/plan"

# jump_planner select: a one-entry library made from a shipped trajectory; chosen, then refused (another family:
# no candidate, its distance is not a number and comes out as null or a number, never NaN).
lib="$work/library"
mkdir -p "$lib"
cp "$data/front_jump_0p4.traj" "$lib/"
cat > "$lib/index.yaml" <<'YAML'
format: jump_library_index
version: 1
robot: mini_cheetah
entries:
  - id: front_jump_0p4
    family: front_jump
    file: front_jump_0p4.traj
    feasible: true
    violated: []
    task: {distance: 0.4, rotation: 0, landing_height: 0, landing_surface_start: 0, obstacles: []}
    pos_d: [0.4, 0, 0.3]
    rpy_d: [0, 0, 0]
    optimal_energy_cost: 20.5
    optimal_design: [0.1, 0.2]
    optimal_3phase_time: [0.2, 0.2, 0.3]
YAML
json select "0" "$bin/jump_planner" select --library "$lib" --family front_jump --distance 0.4 --json
field select 'j["ok"] is True and j["id"] == "front_jump_0p4"'
json select_refused "3" "$bin/jump_planner" select --library "$lib" --family back_flip --json
field select_refused 'j["ok"] is False and j["rule"] == "none"'
refused select_nan "$bin/jump_planner" select --library "$lib" --family front_jump --distance nan --json

# sim_jump: the analytic hop, a library entry (the playback tracker: quick), certification without writing.
json sim_hop "0,3" "$bin/sim_jump" --hop --controller playback --json
field sim_hop '"success" in j and "landing_position_error_m" in j'
json sim_library "0,3" "$bin/sim_jump" --library "$lib" --family front_jump --distance 0.4 --controller playback \
  --allow-uncertified --json
json sim_certify "0,3" "$bin/sim_jump" --certify --library "$lib" --controller playback --no-write --quiet --json
field sim_certify 'j["ran"] == 1 and len(j["results"]) == 1 and "certification" in j["results"][0]'
refused sim_nan "$bin/sim_jump" --hop --distance nan --json

# sim_contact_study: one ratio (three short runs), one JSON object.
json contact_study "0" "$bin/sim_contact_study" --ratios 0.3 --json
field contact_study 'len(j["runs"]) == 3'

# sim_reference: a synthetic crouch plan (no jump: exit 3), the metrics of a run that never took off.
python3 - "$work/crouch.dat" <<'PY'
import struct, sys
row = [0.0] * 22
row[3], row[4], row[5], row[6] = -1.25, 2.35, -1.2, 2.3   # front hip, knee, rear hip, knee
with open(sys.argv[1], "wb") as f:
    for _ in range(300):
        f.write(struct.pack("<22f", *row))
PY
json sim_reference "0,3" "$bin/sim_reference" --plan front_jump --file "$work/crouch.dat" --json
field sim_reference '"metrics" in j and j["rows"] == 300'

echo "$((checks - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
