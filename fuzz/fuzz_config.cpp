// One YAML config loader per build of this file (JUMP_FUZZ_CONFIG = 1 robot, 2 planner, 3 controller, 4 sim,
// 5 CAN, 6 process). The loaders read a path: the input goes into a memory file. A loader may refuse the
// input (ConfigError, a YAML exception: both std::exception); anything else (a crash, a sanitizer report, an
// exception of another type, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <exception>

#include "fuzz_support.h"

#if JUMP_FUZZ_CONFIG == 1
#include "jump/robot_model.h"
#define JUMP_FUZZ_LOAD(path) (void)jump::loadRobotModel(path)
#elif JUMP_FUZZ_CONFIG == 2
#include "jump_planner/planner_config.h"
#define JUMP_FUZZ_LOAD(path) (void)jump::planner::loadPlannerConfig(path)
#elif JUMP_FUZZ_CONFIG == 3
#include "jump_fsm/controller_config.h"
#define JUMP_FUZZ_LOAD(path) (void)jump::fsm::validateControllerConfig(jump::fsm::loadControllerConfig(path))
#elif JUMP_FUZZ_CONFIG == 4
#include "jump_sim/sim_config.h"
#define JUMP_FUZZ_LOAD(path) (void)jump::sim::loadSimConfig(path)
#elif JUMP_FUZZ_CONFIG == 5
#include "jump_can/can_config.h"
#define JUMP_FUZZ_LOAD(path) (void)jump::can::loadCanConfig(path)
#elif JUMP_FUZZ_CONFIG == 6
#include "jump_ctrl/process_config.h"
#define JUMP_FUZZ_LOAD(path) (void)jump::fsm::loadProcessConfig(path)
#else
#error "JUMP_FUZZ_CONFIG must be 1..6"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static jump::fuzz::MemoryFile file;
  const std::string& path = file.set(data, size);
  try {
    JUMP_FUZZ_LOAD(path);
  } catch (const std::exception&) {
    // Refused: the loader's answer to a bad file.
  }
  return 0;
}
