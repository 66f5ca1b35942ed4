# Google Benchmark executables, one per area (bench/<area>/). Run them by hand or via scripts/bench.sh.
file(GLOB _bench_areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_area ${_bench_areas})
  if(IS_DIRECTORY ${_area} AND EXISTS ${_area}/CMakeLists.txt)
    add_subdirectory(${_area})
  endif()
endforeach()
