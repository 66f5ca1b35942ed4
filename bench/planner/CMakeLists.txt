if(TARGET jump::planner)
  add_executable(bench_planner bench_fitness.cpp)
  target_link_libraries(bench_planner PRIVATE jump::planner benchmark::benchmark_main)
endif()
