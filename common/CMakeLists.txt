# common: robot model, kinematics, dynamics, task, trajectory and library formats. Depends on nothing of ours.
file(GLOB JUMP_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(jump_common ${JUMP_COMMON_SOURCES})
add_library(jump::common ALIAS jump_common)
set_target_properties(jump_common PROPERTIES EXPORT_NAME common)
target_compile_features(jump_common PUBLIC cxx_std_17)
target_include_directories(jump_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(jump_common PUBLIC Eigen3::Eigen yaml-cpp)
# The build tree's configuration (step 5 of jump::configDir()); installed binaries and users of the installed
# package find the installed share directory instead.
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/config_dir.cpp APPEND PROPERTY
             COMPILE_DEFINITIONS JUMP_SOURCE_CONFIG_DIR="${JUMP_SOURCE_CONFIG_DIR}")
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The project version for --version (README "Command line"): one place, the CMake project version.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/include/jump/version.h.in ${PROJECT_BINARY_DIR}/generated/include/jump/version.h
               @ONLY)
target_include_directories(jump_common PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>)
install(FILES ${PROJECT_BINARY_DIR}/generated/include/jump/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/jump)
# JSON text (json_text.cpp) is written by nlohmann-json, a header-only build dependency only: nothing of it is
# in the installed headers, so users of the package do not need it.
target_link_libraries(jump_common PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

# jump_cli: what every program's command line shares (README "Command line"): CLI11 parsing with the exit
# codes, strict numbers, --version, the task flags, JSON output (nlohmann-json) and the progress bar. Internal
# to the programs (not installed).
file(GLOB JUMP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(jump_cli STATIC ${JUMP_CLI_SOURCES})
target_compile_features(jump_cli PUBLIC cxx_std_17)
target_include_directories(jump_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli/include)
target_link_libraries(jump_cli PUBLIC jump::common CLI11::CLI11 nlohmann_json::nlohmann_json)
