# Solver study: per-evaluation costs (jump problem per suite task, NLopt adapter overhead).
add_executable(bench_study bench_study.cpp)
target_link_libraries(bench_study PRIVATE jump::planner_study benchmark::benchmark_main)
