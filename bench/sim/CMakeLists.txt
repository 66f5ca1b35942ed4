# Real-time factor of the MuJoCo plant alone and with a controller in the loop (the project's FSM and the
# sim's playback controller).
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE jump::sim benchmark::benchmark_main jump_sim_fsm)
target_compile_definitions(bench_sim PRIVATE JUMP_SIM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/sim/data")
