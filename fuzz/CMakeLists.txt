# libFuzzer harnesses (docs/fuzzing.md). Included by the top-level CMakeLists only with -DJUMP_BUILD_FUZZ=ON;
# needs clang. scripts/fuzz.sh configures a build directory of its own (build-fuzz) whose every library is
# compiled with -fsanitize=fuzzer-no-link,address,undefined; the harnesses link -fsanitize=fuzzer.
# One ctest test per target, label `fuzz`: a bounded run (JUMP_FUZZ_SECONDS each) from the seed corpus in
# fuzz/corpus/<target>/ (kept inputs of fixed findings included), new inputs into the build tree.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "JUMP_BUILD_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++; scripts/fuzz.sh sets it)")
endif()
set(JUMP_FUZZ_SECONDS 15 CACHE STRING "Seconds of fuzzing per target in the ctest run (label fuzz)")
# The two slowest targets (a controller tick or a bus exchange per step: 60-110 executions per second) get their
# own budget, so that they too make thousands of executions in a short CI run.
set(JUMP_FUZZ_SLOW_SECONDS 45 CACHE STRING "Seconds per target of fuzz_lcm_command and fuzz_bus_manager (label fuzz)")
set(JUMP_FUZZ_SLOW_TARGETS fuzz_lcm_command fuzz_bus_manager)

# The two planner and one sim source files whose loaders are fuzzed, without the rest of those libraries
# (NLopt, MuJoCo).
add_library(jump_fuzz_planner_parts STATIC ${CMAKE_SOURCE_DIR}/planner/src/formulation/planner_config.cpp
                                           ${CMAKE_SOURCE_DIR}/planner/src/library/library_spec.cpp)
target_include_directories(jump_fuzz_planner_parts PUBLIC ${CMAKE_SOURCE_DIR}/planner/include)
target_link_libraries(jump_fuzz_planner_parts PUBLIC jump::common yaml-cpp)
add_library(jump_fuzz_sim_parts STATIC ${CMAKE_SOURCE_DIR}/sim/src/sim_config.cpp)
target_include_directories(jump_fuzz_sim_parts PUBLIC ${CMAKE_SOURCE_DIR}/sim/include)
target_link_libraries(jump_fuzz_sim_parts PUBLIC jump::common yaml-cpp)

set(JUMP_FUZZ_TARGETS)
function(jump_fuzz_target name source)
  add_executable(${name} ${source})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE JUMP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz/bin)
  set(work ${CMAKE_BINARY_DIR}/fuzz/work/${name})
  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set(seconds ${JUMP_FUZZ_SECONDS})
  if(name IN_LIST JUMP_FUZZ_SLOW_TARGETS)
    set(seconds ${JUMP_FUZZ_SLOW_SECONDS})
  endif()
  # New inputs go into the build tree's work corpus (first directory); the seeds are only read.
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -E env UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
                   ASAN_OPTIONS=detect_leaks=1:abort_on_error=0
                   $<TARGET_FILE:${name}> -max_total_time=${seconds} -timeout=10 -rss_limit_mb=2048
                   -print_final_stats=1 -artifact_prefix=${CMAKE_BINARY_DIR}/fuzz/artifacts/${name}- ${work} ${seeds})
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  set_property(TEST ${name} APPEND PROPERTY FIXTURES_REQUIRED jump_fuzz_dirs)
  set(JUMP_FUZZ_TARGETS ${JUMP_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

jump_fuzz_target(fuzz_trajectory fuzz_trajectory.cpp jump::common)
jump_fuzz_target(fuzz_library_index fuzz_library_index.cpp jump::common)
jump_fuzz_target(fuzz_library_load fuzz_library_load.cpp jump::common)
jump_fuzz_target(fuzz_library_spec fuzz_library_spec.cpp jump_fuzz_planner_parts)
set(config_names robot planner controller sim can process)
set(config_libs "jump::common" "jump_fuzz_planner_parts" "jump::fsm" "jump_fuzz_sim_parts" "jump::robot_interface"
                "jump_ctrl_process")
foreach(i RANGE 0 5)
  list(GET config_names ${i} n)
  list(GET config_libs ${i} lib)
  math(EXPR id "${i} + 1")
  jump_fuzz_target(fuzz_config_${n} fuzz_config.cpp ${lib})
  target_compile_definitions(fuzz_config_${n} PRIVATE JUMP_FUZZ_CONFIG=${id})
endforeach()
jump_fuzz_target(fuzz_lcm_command fuzz_lcm_command.cpp jump_ctrl_process)
jump_fuzz_target(fuzz_can_frames fuzz_can_frames.cpp jump::robot_interface)
jump_fuzz_target(fuzz_bus_manager fuzz_bus_manager.cpp jump::robot_interface Threads::Threads)

# The work corpora and the artifact directory (libFuzzer needs them to exist): a fixture every fuzz test needs.
set(fuzz_dirs ${CMAKE_BINARY_DIR}/fuzz/artifacts)
foreach(t ${JUMP_FUZZ_TARGETS})
  list(APPEND fuzz_dirs ${CMAKE_BINARY_DIR}/fuzz/work/${t})
endforeach()
add_test(NAME fuzz_dirs COMMAND ${CMAKE_COMMAND} -E make_directory ${fuzz_dirs})
set_tests_properties(fuzz_dirs PROPERTIES FIXTURES_SETUP jump_fuzz_dirs)
set_tests_properties(fuzz_dirs PROPERTIES LABELS fuzz)
add_custom_target(fuzz_all DEPENDS ${JUMP_FUZZ_TARGETS})
