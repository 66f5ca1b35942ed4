#!/usr/bin/env bash
# The project's test command: installs dependencies, builds, runs every test through ctest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh"
"$root/scripts/build.sh"
build_dir="${JUMP_BUILD_DIR:-$root/build}"
ctest --test-dir "$build_dir" --output-on-failure -j "${JUMP_TEST_JOBS:-2}" "$@"
