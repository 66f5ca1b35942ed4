# The installed package from the outside: `cmake --install` of this build tree into a temporary prefix, then
# a separate CMake project (consumer/) configured and built against it with find_package(quadruped_jump),
# which loads the shipped robot and controller configuration from the prefix and runs the controller.
# Reuses the built tree (install, not rebuild); needs the whole build to exist (scripts/build.sh).
add_test(NAME package_install_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_package.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CURRENT_BINARY_DIR}/work ${CMAKE_COMMAND}
                 ${CMAKE_CXX_COMPILER})
set_tests_properties(package_install_consumer PROPERTIES LABELS "package" TIMEOUT 300)
