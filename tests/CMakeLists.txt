# Every tests/<area>/ with a CMakeLists.txt registers its GoogleTest executables with ctest.
include(GoogleTest)
file(GLOB _test_areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_area ${_test_areas})
  if(IS_DIRECTORY ${_area} AND EXISTS ${_area}/CMakeLists.txt)
    add_subdirectory(${_area})
  endif()
endforeach()
