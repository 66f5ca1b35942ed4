#!/usr/bin/env bash
# The project's test command: installs dependencies, builds, runs every test through ctest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh"
"$root/scripts/build.sh"
build_dir="${JUMP_BUILD_DIR:-$root/build}"
ctest --test-dir "$build_dir" --output-on-failure -j "${JUMP_TEST_JOBS:-2}" "$@"
# The fuzz label (docs/fuzzing.md) needs its own clang build (build-fuzz/): JUMP_FUZZ=1 adds it (build ~7 min
# from scratch on 2 cores, run ~4 min; scripts/fuzz.sh).
if [ "${JUMP_FUZZ:-0}" = 1 ]; then
  "$root/scripts/fuzz.sh"
fi
# The ASan + UBSan build of the unit tests without MuJoCo or the planner (build-asan/, scripts/sanitize.sh):
# JUMP_SANITIZE=1 adds it.
if [ "${JUMP_SANITIZE:-0}" = 1 ]; then
  "$root/scripts/sanitize.sh"
fi
