# The Cheetah-Software adapter (docs/plugin.md):
#  - jump::cheetah_adapter: OptimalJumpCore, the Cheetah-independent half (our jump state, leg controller,
#    estimator and safety checks behind a plain-array interface), installed with the package;
#  - FSM_State_OptimalJump.h/.cpp: the FSM_State<T> that a Cheetah-Software tree compiles (installed to
#    share/quadruped_jump/cheetah_software_adapter/ to be copied into user/MIT_Controller/FSM_States/);
#  - stand_in/: our minimal stand-in of the Cheetah-Software declarations the adapter uses, for the test
#    (tests/cheetah_adapter/), never installed.
add_library(jump_cheetah_adapter src/optimal_jump_core.cpp)
add_library(jump::cheetah_adapter ALIAS jump_cheetah_adapter)
set_target_properties(jump_cheetah_adapter PROPERTIES EXPORT_NAME cheetah_adapter)
# The header is C++11 and Eigen-free: a Cheetah-Software tree (C++14, its own Eigen) links this library
# without inheriting our standard or include paths; our libraries are link-only dependencies.
target_compile_features(jump_cheetah_adapter PRIVATE cxx_std_17)
target_include_directories(jump_cheetah_adapter PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                       $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(jump_cheetah_adapter PRIVATE jump::fsm)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES FSM_State_OptimalJump.h FSM_State_OptimalJump.cpp
        DESTINATION ${JUMP_INSTALL_DATADIR}/cheetah_software_adapter)

if(JUMP_BUILD_TESTS)
  # The stand-in tree: include paths as in Cheetah-Software (common/include, user/MIT_Controller and the
  # FSM_States folder the adapter's files are copied into).
  add_library(jump_cheetah_stand_in INTERFACE)
  target_include_directories(jump_cheetah_stand_in INTERFACE
    ${CMAKE_CURRENT_SOURCE_DIR}/stand_in/common/include
    ${CMAKE_CURRENT_SOURCE_DIR}/stand_in/user/MIT_Controller
    ${CMAKE_CURRENT_SOURCE_DIR}/stand_in/user/MIT_Controller/FSM_States
    ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(jump_cheetah_stand_in INTERFACE Eigen3::Eigen)
  # FSM_State_OptimalJump compiled as a Cheetah-Software tree compiles it: C++14 and Cheetah-Software's
  # warning flags (its top-level CMakeLists.txt), against the stand-in headers.
  add_library(jump_cheetah_fsm_state_stand_in STATIC FSM_State_OptimalJump.cpp)
  set_target_properties(jump_cheetah_fsm_state_stand_in PROPERTIES CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON)
  target_compile_options(jump_cheetah_fsm_state_stand_in PRIVATE -Wcast-align -Wdisabled-optimization -Wformat=2
                         -Winit-self -Wmissing-include-dirs -Woverloaded-virtual -Wshadow -Wsign-promo -Werror)
  target_link_libraries(jump_cheetah_fsm_state_stand_in PUBLIC jump_cheetah_stand_in jump::cheetah_adapter)
endif()
