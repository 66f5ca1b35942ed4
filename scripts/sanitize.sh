#!/usr/bin/env bash
# Builds the unit tests that need neither MuJoCo nor the planner with AddressSanitizer + UndefinedBehaviorSanitizer
# (clang, as the fuzz build; every UB report fatal) in their own build directory and runs them through ctest (docs/fuzzing.md,
# "Sanitizer build": what is left out and why, measured times).
#   scripts/sanitize.sh [--with-planner] [ctest arguments...]
#   --with-planner also builds and runs the library tests (test_library, test_library_no_alloc: they link the
#   planner; much longer build).
# Environment: JUMP_ASAN_BUILD_DIR (default build-asan), JUMP_JOBS (default 2), JUMP_TEST_JOBS (default 2).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${JUMP_ASAN_BUILD_DIR:-$root/build-asan}"
jobs="${JUMP_JOBS:-2}"
targets=(test_common test_fsm_transitions test_jump_math test_jump_commands test_jump_e2e test_controller_config
         test_takeoff_odometry test_obstacle_flight_clock test_lcm_process test_command_auth test_can_host)
if [ "${1:-}" = "--with-planner" ]; then
  shift
  targets+=(test_library test_library_no_alloc)
fi
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined"
# clang: gcc 12's UBSan reports a null member access inside liblcm's own header (lcm-cpp-impl.hpp, the typed
# subscription's callback) for every handled message, which clang's does not (docs/fuzzing.md).
command -v clang++ >/dev/null || { echo "sanitize.sh: clang++ not found (scripts/install_deps.sh installs clang)" >&2; exit 1; }
cmake -S "$root" -B "$build_dir" -G Ninja "${launcher[@]}" -DCMAKE_BUILD_TYPE=Asan \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS_ASAN="$flags" -DCMAKE_CXX_FLAGS_ASAN="$flags" >/dev/null
cmake --build "$build_dir" --target "${targets[@]}" -j "$jobs"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:check_initialization_order=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# Only the tests of the binaries built above: ctest lists every other gtest binary as <target>_NOT_BUILT, and
# the script tests (HIL guest, two-process LCM sessions, study runs) need binaries this build does not make.
exec ctest --test-dir "$build_dir" --output-on-failure -j "${JUMP_TEST_JOBS:-2}" \
  -E "_NOT_BUILT|^can_hil_|^lcm_(python_venv|two_process_session|auth_session)$|^study_" "$@"
