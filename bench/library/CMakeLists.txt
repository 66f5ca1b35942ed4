add_executable(bench_library bench_library.cpp)
target_link_libraries(bench_library PRIVATE jump::common benchmark::benchmark_main)
