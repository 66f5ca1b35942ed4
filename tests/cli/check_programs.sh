#!/usr/bin/env bash
# Every program's command line (README "Command line"): --help and --version exit 0 (the version is the
# project's), an unknown flag and a bad number exit 2 with a message, old spellings are refused with their new
# name; names are matched exactly. Nothing here touches the network, a robot or a long computation: every
# failing command line is refused before the program does anything.
#   check_programs.sh VERSION PROGRAM...
set -uo pipefail
version="$1"; shift
failures=0
checks=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
# expect RC COMMAND...: runs COMMAND (stdin closed, 20 s at most), fails unless it exits with RC.
expect() {
  local want="$1"; shift
  checks=$((checks + 1))
  out="$(timeout 20 "$@" 2>&1 < /dev/null)"
  local rc=$?
  if [ "$rc" -ne "$want" ]; then
    fail "expected exit $want, got $rc: ${*##*/}"
    echo "$out" | head -5 | sed 's/^/    /' >&2
  fi
}
# has TEXT: the last command's output contains TEXT.
has() { checks=$((checks + 1)); grep -qF -- "$1" <<< "$out" || fail "expected '$1' in the output of the last command: $(echo "$out" | head -3)"; }

for prog in "$@"; do
  name="$(basename "$prog")"
  expect 0 "$prog" --help
  has "--version"
  has "Exit status"
  expect 0 "$prog" --version
  has "$name $version"
  expect 2 "$prog" --no-such-flag
  has "no-such-flag"
  case "$name" in
    jump_planner)
      expect 2 "$prog"
      expect 2 "$prog" no_such_command
      for sub in plan compare library select merge; do
        expect 0 "$prog" "$sub" --help
        expect 0 "$prog" "$sub" --version
        expect 2 "$prog" "$sub" --no-such-flag
      done
      expect 2 "$prog" plan --family front_jump --distance abc
      has "not a number"
      expect 2 "$prog" plan --family front_jump --distance 0.4x
      expect 2 "$prog" plan --family front_jump --distance nan
      has "finite"
      expect 2 "$prog" plan --family front_jump --distance inf
      expect 2 "$prog" plan --family front_jump --distance ""
      expect 2 "$prog" plan --family front_jump --budget 1.5
      has "integer"
      expect 2 "$prog" plan --family front_jump --seed -1
      expect 2 "$prog" plan --family front_jump --threads abc
      expect 2 "$prog" plan --family front_jump --ground-obstacle 0.3,0.4
      has "START,END,HEIGHT"
      expect 2 "$prog" plan --family front_jump --ground-obstacle 0.3,0.4,abc
      has "not a number"
      expect 2 "$prog" plan --family frontjump
      has "unknown family"
      expect 2 "$prog" plan --preset window_30cm --distance 0.5
      has "--preset"
      expect 2 "$prog" plan --family front_jump --landing-start 0.2
      has "renamed --landing-surface-start"
      expect 2 "$prog" plan --family front_jump --robot x.yaml
      has "renamed --robot-config"
      expect 2 "$prog" plan --family front_jump --config x.yaml
      has "renamed --planner-config"
      expect 2 "$prog" select --library . --family front_jump --distance nan
      expect 2 "$prog" library --spec x.yaml --threads abc
      expect 2 "$prog" library --spec x.yaml --shard 3/2
      expect 2 "$prog" compare --quick --seeds 0x10
      expect 2 "$prog" compare --quick --budget -5
      expect 2 "$prog" compare --quick --shard a/b
      expect 2 "$prog" compare --quick --robot x.yaml
      has "renamed --robot-config"
      expect 2 "$prog" compare --summarize a --quick
      ;;
    sim_jump)
      expect 2 "$prog" --hop --distance abc
      expect 2 "$prog" --hop --distance nan
      expect 2 "$prog" --certify --library . --threads 1.5
      expect 2 "$prog" --certify --library . --jobs 2
      has "renamed --threads"
      expect 2 "$prog" --hop --seed -1
      expect 2 "$prog" --library . --family front_jump --ground-obstacle 0.1,0.2
      expect 2 "$prog" --library . --family front_jump --obstacle ground:0.1:0.2:0.1
      has "--ground-obstacle"
      expect 2 "$prog" --library . --family front_jump --landing-start 0.3
      expect 2 "$prog" --hop --controller fms
      has "unknown controller"
      expect 2 "$prog" --hop --family front_jump
      expect 2 "$prog" --certify
      has "needs --library"
      ;;
    sim_reference)
      expect 2 "$prog" --plan moon_jump --file x.dat
      has "unknown plan"
      expect 2 "$prog" --plan back_flip
      expect 2 "$prog" --plan back_flip --file x.dat --robot x.yaml
      has "renamed --robot-config"
      ;;
    sim_contact_study)
      expect 2 "$prog" --ratios 0.3,abc
      expect 2 "$prog" --impratio inf
      expect 2 "$prog" --impratio 1e999
      ;;
    jump_ctrl)
      expect 2 "$prog" --duration abc
      expect 2 "$prog" --duration -1
      expect 2 "$prog" --exit-after-jumps -1
      expect 2 "$prog" --exit-after-jumps 1.5
      expect 2 "$prog" --backend simulator
      has "unknown backend"
      expect 2 "$prog" --jump-preset windows_30cm
      expect 2 "$prog" --library x --synthetic-library
      expect 2 "$prog" --realtime --fast
      expect 2 "$prog" --key k --insecure
      expect 2 "$prog" --config c.yaml
      has "renamed --controller-config"
      ;;
    jump_cmd)
      # Usage errors come before LCM is opened (tests/cli/check_jump_cmd.sh listens to make sure).
      expect 2 "$prog"
      expect 2 "$prog" --timeout abc status
      expect 2 "$prog" --timeout 0 status
      expect 2 "$prog" arm abc
      expect 2 "$prog" arm nan
      expect 2 "$prog" mode stand-up
      has "unknown mode 'stand-up'"
      expect 2 "$prog" mode 1
      expect 2 "$prog" mode STAND_UP
      expect 2 "$prog" mode jump
      expect 2 "$prog" mode stand_up --seq -1
      expect 2 "$prog" mode stand_up --seq 2147483648
      expect 2 "$prog" jump 17
      has "unknown family '17'"
      expect 2 "$prog" jump front_jump --distance nan
      expect 2 "$prog" jump front_jump --distance 0.2x
      expect 2 "$prog" jump front_jump --surface-start 0.1
      has "renamed --landing-surface-start"
      expect 2 "$prog" jump front_jump --distance -0.2
      has "positive distance"
      expect 2 "$prog" jump front_jump --family rear_jump
      expect 2 "$prog" jump --preset window_30cm --distance 0.5
      expect 2 "$prog" jump
      has "no task"
      expect 2 "$prog" wait --jumps 1.5
      expect 2 "$prog" wait --state passive
      has "unknown state"
      expect 2 "$prog" keygen
      ;;
    jump_can_tool)
      expect 2 "$prog"
      expect 2 "$prog" listen --interface vcan0 --count abc
      expect 2 "$prog" listen --interface vcan0 --timeout nan
      expect 2 "$prog" listen --interface vcan0 --timeout-s 2
      has "renamed --timeout"
      expect 2 "$prog" send --interface vcan0 --id -1
      expect 2 "$prog" send --interface vcan0 --id 1 --p 1.0.0
      expect 2 "$prog" special --interface vcan0 --id 1 --frame enters
      expect 2 "$prog" --config x.yaml listen --interface vcan0
      has "renamed --can-config"
      ;;
    jump_motor_emulator)
      expect 2 "$prog" --duration abc
      expect 2 "$prog" --drop-probability nan
      expect 2 "$prog" --late-motor 1.5
      expect 2 "$prog" --plant rigd
      expect 2 "$prog" --duration-s 5
      has "renamed --duration"
      ;;
    *)
      fail "no bad-number case for $name"
      ;;
  esac
done
echo "$((checks - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
