add_executable(bench_planner bench_fitness.cpp bench_stages.cpp bench_plan_times.cpp)
target_include_directories(bench_planner PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)
target_link_libraries(bench_planner PRIVATE jump::planner benchmark::benchmark_main)
