#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/) with clang under ASan + UBSan in their own build directory and runs
# them (docs/fuzzing.md).
#   scripts/fuzz.sh                    build, then the bounded run: ctest -L fuzz (JUMP_FUZZ_SECONDS per target,
#                                      JUMP_FUZZ_SLOW_SECONDS for fuzz_lcm_command and fuzz_bus_manager)
#   scripts/fuzz.sh --build-only       build only
#   scripts/fuzz.sh --long SECONDS [TARGET...]   a longer run of each target (default: all), corpus kept in
#                                      the build tree (build-fuzz/fuzz/work/<target>), findings in .../artifacts
# Environment: JUMP_FUZZ_BUILD_DIR (default build-fuzz), JUMP_JOBS (build jobs, default 2),
# JUMP_FUZZ_SECONDS (bounded run per target, default 15), JUMP_FUZZ_SLOW_SECONDS (the two slowest targets,
# default 45), JUMP_TEST_JOBS (targets run at once, default 1). scripts/test.sh runs it with a shorter budget.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${JUMP_FUZZ_BUILD_DIR:-$root/build-fuzz}"
jobs="${JUMP_JOBS:-2}"
seconds="${JUMP_FUZZ_SECONDS:-15}"
slow_seconds="${JUMP_FUZZ_SLOW_SECONDS:-45}"
mode=ci
long_seconds=0
targets=()
case "${1:-}" in
  --build-only) mode=build; shift ;;
  --long) mode=long; long_seconds="${2:?--long SECONDS}"; shift 2; targets=("$@") ;;
  "") ;;
  *) echo "usage: $0 [--build-only | --long SECONDS [TARGET...]]" >&2; exit 2 ;;
esac

command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (scripts/install_deps.sh installs clang)" >&2; exit 1; }
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all"
cmake -S "$root" -B "$build_dir" -G Ninja -DJUMP_BUILD_FUZZ=ON -DJUMP_FUZZ_SECONDS="$seconds" -DJUMP_FUZZ_SLOW_SECONDS="$slow_seconds" \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}" \
  -DCMAKE_BUILD_TYPE=Fuzz -DCMAKE_C_FLAGS_FUZZ="$flags" -DCMAKE_CXX_FLAGS_FUZZ="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS_FUZZ="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS_FUZZ="-fsanitize=address,undefined" >/dev/null
cmake --build "$build_dir" --target fuzz_all -j "$jobs"

case "$mode" in
  build) exit 0 ;;
  ci) exec ctest --test-dir "$build_dir" -L fuzz --output-on-failure -j "${JUMP_TEST_JOBS:-1}" ;;
  long)
    [ ${#targets[@]} -gt 0 ] || mapfile -t targets < <(cd "$root/fuzz/corpus" && ls)
    status=0
    for t in "${targets[@]}"; do
      mkdir -p "$build_dir/fuzz/work/$t" "$build_dir/fuzz/artifacts"
      echo "fuzz.sh: $t for $long_seconds s"
      UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 "$build_dir/fuzz/bin/$t" -max_total_time="$long_seconds" \
        -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$build_dir/fuzz/artifacts/$t-" \
        "$build_dir/fuzz/work/$t" "$root/fuzz/corpus/$t" || { status=1; echo "fuzz.sh: $t: FINDING (see above)"; }
    done
    exit "$status" ;;
esac
