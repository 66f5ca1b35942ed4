# Library tests (JUMP_BUILD_PLANNER): selector (incl. an allocation-counting executable), loading, spec expansion, builder
# (resume, kill, shards, merge) with a fake planner, and one small planner-backed build.
add_executable(test_library test_selector.cpp test_library_load.cpp test_library_spec.cpp test_library_build.cpp)
target_link_libraries(test_library PRIVATE jump::planner jump::common GTest::gtest_main)
gtest_discover_tests(test_library DISCOVERY_TIMEOUT 60)

# Replaces the global operator new: its own executable.
add_executable(test_library_no_alloc test_selector_no_alloc.cpp)
target_link_libraries(test_library_no_alloc PRIVATE jump_test_allocation_counter jump::planner jump::common GTest::gtest_main)
gtest_discover_tests(test_library_no_alloc DISCOVERY_TIMEOUT 60)

# With the real planner and the jump_planner binary (tiny budgets).
add_executable(test_library_planner test_library_planner.cpp)
target_link_libraries(test_library_planner PRIVATE jump::planner jump::common GTest::gtest_main)
target_compile_definitions(test_library_planner PRIVATE JUMP_PLANNER_BIN="$<TARGET_FILE:jump_planner>")
add_dependencies(test_library_planner jump_planner)
gtest_discover_tests(test_library_planner DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
