# Real-time factor of the MuJoCo plant alone and with a controller in the loop (the project's FSM when
# fsm_states provides it, the sim's playback controller always).
if(NOT TARGET jump_sim)
  return()
endif()
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE jump::sim benchmark::benchmark_main $<TARGET_NAME_IF_EXISTS:jump_sim_fsm>)
