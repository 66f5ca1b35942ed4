# Solver study: NLopt adapters and the study runner on analytic problems, the study on the real jump
# problem (small budgets), and the CI quick preset of `jump_planner compare`.
add_executable(test_study test_nlopt_adapters.cpp test_study_runner.cpp test_study_jump.cpp)
target_link_libraries(test_study PRIVATE jump::planner_study GTest::gtest_main Threads::Threads)
gtest_discover_tests(test_study DISCOVERY_TIMEOUT 60)

# `jump_planner compare --quick` runs and every solver (the n/a AGS row included) produced a row.
add_test(NAME study_quick_preset
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_quick_preset.sh $<TARGET_FILE:jump_planner>
                 ${CMAKE_CURRENT_BINARY_DIR}/quick_preset)
set_tests_properties(study_quick_preset PROPERTIES TIMEOUT 600)
# Resume after an interruption, shards + merge: the same runs as one uninterrupted study.
add_test(NAME study_resume_shards
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_study_resume.sh $<TARGET_FILE:jump_planner>
                 ${CMAKE_CURRENT_BINARY_DIR}/resume)
set_tests_properties(study_resume_shards PROPERTIES TIMEOUT 300)
