# planner: jump formulation, fitness, optimisers (hand-written DE, NLopt adapters), library builder.
# Sources are globbed: planner/src/*.cpp form the library, planner/app/*.cpp the thin jump_planner binary.
file(GLOB JUMP_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(jump_planner_lib ${JUMP_PLANNER_SOURCES})
add_library(jump::planner ALIAS jump_planner_lib)
set_target_properties(jump_planner_lib PROPERTIES EXPORT_NAME planner)
target_compile_features(jump_planner_lib PUBLIC cxx_std_17)
target_include_directories(jump_planner_lib PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(jump_planner_lib PUBLIC jump::common PRIVATE NLopt::nlopt_cxx Threads::Threads yaml-cpp)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

file(GLOB JUMP_PLANNER_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(jump_planner ${JUMP_PLANNER_APP_SOURCES})
target_link_libraries(jump_planner PRIVATE jump::planner jump_cli yaml-cpp Threads::Threads)
install(TARGETS jump_planner RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
