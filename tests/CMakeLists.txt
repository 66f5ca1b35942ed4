# Every tests/<area>/ with a CMakeLists.txt registers its GoogleTest executables with ctest; areas of optional
# parts (planner, sim, CAN) are added only when their option is on.
include(GoogleTest)

# Shared by the "must not allocate" tests: a counting global operator new (tests/support/).
add_library(jump_test_allocation_counter OBJECT support/allocation_counter.cpp)
target_compile_features(jump_test_allocation_counter PUBLIC cxx_std_17)
target_include_directories(jump_test_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)

set(_optional_areas planner library study sim can)
set(_area_options JUMP_BUILD_PLANNER JUMP_BUILD_PLANNER JUMP_BUILD_PLANNER JUMP_BUILD_SIM JUMP_BUILD_CAN)
file(GLOB _test_areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_area ${_test_areas})
  if(NOT IS_DIRECTORY ${_area} OR NOT EXISTS ${_area}/CMakeLists.txt)
    continue()
  endif()
  get_filename_component(_name ${_area} NAME)
  list(FIND _optional_areas ${_name} _i)
  if(_i GREATER -1)
    list(GET _area_options ${_i} _option)
    if(NOT ${_option})
      continue()
    endif()
  endif()
  add_subdirectory(${_area})
endforeach()
