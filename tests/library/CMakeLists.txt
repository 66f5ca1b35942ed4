# Library tests: selector (incl. an allocation-counting executable), loading, spec expansion, builder
# (resume, kill, shards, merge) with a fake planner, and one small planner-backed build.
if(NOT TARGET jump::planner)
  return()
endif()
add_executable(test_library test_selector.cpp test_library_load.cpp test_library_spec.cpp test_library_build.cpp)
target_link_libraries(test_library PRIVATE jump::planner jump::common GTest::gtest_main)
gtest_discover_tests(test_library DISCOVERY_TIMEOUT 60)

# Replaces the global operator new: its own executable.
add_executable(test_library_no_alloc test_selector_no_alloc.cpp)
target_link_libraries(test_library_no_alloc PRIVATE jump::planner jump::common GTest::gtest_main)
gtest_discover_tests(test_library_no_alloc DISCOVERY_TIMEOUT 60)
