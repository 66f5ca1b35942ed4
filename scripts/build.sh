#!/usr/bin/env bash
# Configures and builds the project into build/ (binaries in build/bin/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${JUMP_BUILD_DIR:-$root/build}"
jobs="${JUMP_JOBS:-$(nproc)}"
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${JUMP_BUILD_TYPE:-Release}"
cmake --build "$build_dir" -j "$jobs"
