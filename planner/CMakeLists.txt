# planner: one folder per room of planner/src, globbed (private headers are included by their room,
# "formulation/jump_model.h"; public ones from include/jump_planner/):
#   formulation/  task setup, design decoding, rollout, flight model, fitness, trajectory, re-simulation, planJump
#   constraints/  the constraint groups
#   optimisers/   the hand-written DE variants and the NLopt adapters
#   library/      library spec, builder, records, merge, warm start
#   study/        the solver-study harness: a target of its own (jump::planner_study) on top of jump::planner
# planner/app/*.cpp form the thin jump_planner binary.
file(GLOB JUMP_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/formulation/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/constraints/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/optimisers/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/library/*.cpp)
add_library(jump_planner_lib ${JUMP_PLANNER_SOURCES})
add_library(jump::planner ALIAS jump_planner_lib)
set_target_properties(jump_planner_lib PROPERTIES EXPORT_NAME planner)
target_compile_features(jump_planner_lib PUBLIC cxx_std_17)
target_include_directories(jump_planner_lib PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(jump_planner_lib PUBLIC jump::common PRIVATE NLopt::nlopt_cxx Threads::Threads yaml-cpp)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The solver study (jump_planner compare, docs/solver-comparison.md): runs, store, report, suite. Its final
# check evaluates the jump problem, so it reads the formulation's private headers.
file(GLOB JUMP_PLANNER_STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/study/*.cpp)
add_library(jump_planner_study ${JUMP_PLANNER_STUDY_SOURCES})
add_library(jump::planner_study ALIAS jump_planner_study)
set_target_properties(jump_planner_study PROPERTIES EXPORT_NAME planner_study)
target_compile_features(jump_planner_study PUBLIC cxx_std_17)
target_include_directories(jump_planner_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(jump_planner_study PUBLIC jump::planner PRIVATE Threads::Threads yaml-cpp)

file(GLOB JUMP_PLANNER_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(jump_planner ${JUMP_PLANNER_APP_SOURCES})
target_link_libraries(jump_planner PRIVATE jump::planner jump::planner_study jump_cli yaml-cpp Threads::Threads)
install(TARGETS jump_planner RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
