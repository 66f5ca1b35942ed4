add_executable(bench_library bench_library.cpp)
target_link_libraries(bench_library PRIVATE jump::common benchmark::benchmark_main)

if(JUMP_BUILD_TESTS)
  # Every benchmark runs to the end: one stopped by SkipWithError prints "ERROR OCCURRED" and still exits 0.
  add_test(NAME bench_library_runs COMMAND bench_library --benchmark_min_time=0.01)
  set_tests_properties(bench_library_runs PROPERTIES FAIL_REGULAR_EXPRESSION "ERROR OCCURRED" TIMEOUT 300)
endif()
