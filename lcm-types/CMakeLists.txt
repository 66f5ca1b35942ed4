# lcm-types: message definitions (Cheetah-Software's leg_control_command_lcmt, leg_control_data_lcmt,
# state_estimator_lcmt; ours: fsm_command_lcmt, jump_command_lcmt, jump_status_lcmt). C++ and Python are
# generated at build time with lcm-gen into the build tree; target jump::lcm_types (headers, SYSTEM).
# Installed: the C++ headers to include/quadruped_jump/lcm, the Python modules to
# share/quadruped_jump/python, the .lcm files to share/quadruped_jump/lcm-types.
file(GLOB JUMP_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
set(JUMP_LCM_CPP_DIR ${CMAKE_CURRENT_BINARY_DIR}/cpp)
set(JUMP_LCM_PY_DIR ${CMAKE_CURRENT_BINARY_DIR}/python)
set(JUMP_LCM_PYTHON_DIR ${JUMP_LCM_PY_DIR} CACHE INTERNAL "Generated Python LCM types")
set(generated)
set(generated_cpp)
foreach(f ${JUMP_LCM_FILES})
  get_filename_component(name ${f} NAME_WE)
  list(APPEND generated ${JUMP_LCM_CPP_DIR}/${name}.hpp ${JUMP_LCM_PY_DIR}/${name}.py)
  list(APPEND generated_cpp ${JUMP_LCM_CPP_DIR}/${name}.hpp)
endforeach()
add_custom_command(
  OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${JUMP_LCM_CPP_DIR} ${JUMP_LCM_PY_DIR}
  COMMAND ${LCM_GEN} --cpp --cpp-hpath ${JUMP_LCM_CPP_DIR} --python --ppath ${JUMP_LCM_PY_DIR} ${JUMP_LCM_FILES}
  DEPENDS ${JUMP_LCM_FILES}
  COMMENT "lcm-gen: C++ and Python message types"
  VERBATIM)
add_custom_target(jump_lcm_types_gen DEPENDS ${generated})
add_library(jump_lcm_types INTERFACE)
add_library(jump::lcm_types ALIAS jump_lcm_types)
set_target_properties(jump_lcm_types PROPERTIES EXPORT_NAME lcm_types)
add_dependencies(jump_lcm_types jump_lcm_types_gen)
target_include_directories(jump_lcm_types SYSTEM INTERFACE $<BUILD_INTERFACE:${JUMP_LCM_CPP_DIR}>
                                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/quadruped_jump/lcm>)
target_link_libraries(jump_lcm_types INTERFACE lcm::lcm)
install(FILES ${generated_cpp} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quadruped_jump/lcm)
install(DIRECTORY ${JUMP_LCM_PY_DIR}/ DESTINATION ${JUMP_INSTALL_DATADIR}/python)
install(FILES ${JUMP_LCM_FILES} DESTINATION ${JUMP_INSTALL_DATADIR}/lcm-types)
