# Planner tests (JUMP_BUILD_PLANNER; tests/CMakeLists.txt adds this folder only then).
add_executable(test_planner
  test_planner_support.cpp
  test_config.cpp
  test_kinematics_model.cpp
  test_grf_mapping.cpp
  test_constraints.cpp
  test_leg_clearance.cpp
  test_fitness.cpp
  test_optimizers.cpp
  test_plan.cpp
  test_showcase_plans.cpp
  test_frontal_showcase.cpp
  test_spin_touchdown.cpp
  test_trajectory_signs.cpp
  test_trajectory_energy.cpp
  test_warm_start.cpp
  test_design_layout.cpp
  test_long_jumps.cpp
)
target_include_directories(test_planner PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)
target_link_libraries(test_planner PRIVATE jump::planner GTest::gtest_main)
add_dependencies(test_planner jump_planner)
target_compile_definitions(test_planner PRIVATE JUMP_PLANNER_BIN="$<TARGET_FILE:jump_planner>")
gtest_discover_tests(test_planner DISCOVERY_TIMEOUT 60)
