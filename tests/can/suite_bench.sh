# needs: bench_can
# The CAN benchmark (not part of ctest; a documented command): `scripts/can/run_hil.sh --suite bench`.
# Runs in the qemu guest under TCG emulation unless this kernel has CAN: quote figures with that caveat.
. "$(dirname "$0")/hil_lib.sh"
plan 1
if run_logged bench 600 "$JUMP_BIN/bench_can" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true; then
  grep -E 'BM_|^---|Benchmark' "$JUMP_WORK/bench.out" | while IFS= read -r line; do log "$line"; done
  if grep -q 'BM_TickRoundTrip.*_median' "$JUMP_WORK/bench.out"; then
    pass bench_can
  else
    fail bench_can "no BM_TickRoundTrip median"
  fi
else
  fail bench_can "bench_can failed"
  log_tail "$JUMP_WORK/bench.out" 20
fi
finish_suite
