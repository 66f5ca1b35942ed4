# Solver study: NLopt adapters on analytic problems, the study runner, and the CI quick preset.
if(NOT TARGET jump::planner)
  return()  # the planner library has no sources yet
endif()
add_executable(test_study test_nlopt_adapters.cpp test_study_runner.cpp)
target_link_libraries(test_study PRIVATE jump::planner GTest::gtest_main Threads::Threads)
gtest_discover_tests(test_study DISCOVERY_TIMEOUT 60)
