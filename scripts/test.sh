#!/usr/bin/env bash
# The project's test command: installs dependencies, builds, runs every test through ctest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh"
"$root/scripts/build.sh"
build_dir="${JUMP_BUILD_DIR:-$root/build}"
ctest --test-dir "$build_dir" --output-on-failure -j "${JUMP_TEST_JOBS:-2}" "$@"
# The fuzz label (docs/fuzzing.md): 13 libFuzzer targets under ASan + UBSan in their own clang build
# (build-fuzz/), a short bounded run of each: JUMP_FUZZ_SECONDS 6 per target, JUMP_FUZZ_SLOW_SECONDS 24 for the
# two slowest. On by default; JUMP_FUZZ=0 leaves it out. The longer run: scripts/fuzz.sh (15 s / 45 s), --long.
if [ "${JUMP_FUZZ:-1}" = 1 ]; then
  JUMP_FUZZ_SECONDS="${JUMP_FUZZ_SECONDS:-6}" JUMP_FUZZ_SLOW_SECONDS="${JUMP_FUZZ_SLOW_SECONDS:-24}" \
    JUMP_TEST_JOBS="${JUMP_TEST_JOBS:-2}" "$root/scripts/fuzz.sh"
fi
# The ASan + UBSan build of the unit tests without MuJoCo or the planner (build-asan/, scripts/sanitize.sh):
# JUMP_SANITIZE=1 adds it.
if [ "${JUMP_SANITIZE:-0}" = 1 ]; then
  "$root/scripts/sanitize.sh"
fi
