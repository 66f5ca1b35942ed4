add_executable(test_common
  test_kinematics.cpp
  test_srb_dynamics.cpp
  test_robot_model.cpp
  test_trajectory_file.cpp
  test_library_index.cpp
  test_composite_inertia.cpp
  test_json_text.cpp
  test_config_dir.cpp
  test_rotation.cpp
  test_yaml_fields.cpp
)
target_link_libraries(test_common PRIVATE jump::common GTest::gtest_main)
gtest_discover_tests(test_common DISCOVERY_TIMEOUT 60)
