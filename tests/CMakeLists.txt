# Every tests/<area>/ with a CMakeLists.txt registers its GoogleTest executables with ctest.
include(GoogleTest)

# Shared by the "must not allocate" tests: a counting global operator new (tests/support/).
add_library(jump_test_allocation_counter OBJECT support/allocation_counter.cpp)
target_include_directories(jump_test_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)

file(GLOB _test_areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_area ${_test_areas})
  if(IS_DIRECTORY ${_area} AND EXISTS ${_area}/CMakeLists.txt)
    add_subdirectory(${_area})
  endif()
endforeach()
