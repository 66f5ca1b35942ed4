# Controller tick benchmarks (fsm_states/): one runOnce() in each stage of the jump state.
add_executable(bench_fsm_tick bench_fsm_tick.cpp)
target_link_libraries(bench_fsm_tick PRIVATE jump::fsm benchmark::benchmark_main)
