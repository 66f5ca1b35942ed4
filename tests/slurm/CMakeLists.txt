# docs/library.md's Slurm job array on a single-node Slurm started by the test (tests/slurm/test_slurm_library.sh;
# needs root and the Slurm and munge packages of scripts/install_deps.sh).
if(NOT JUMP_BUILD_PLANNER)
  return()
endif()
add_test(NAME slurm_library_array
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_library.sh --build-dir ${PROJECT_BINARY_DIR} --timeout 900)
set_tests_properties(slurm_library_array PROPERTIES LABELS "slurm" TIMEOUT 1000 SKIP_RETURN_CODE 77)
