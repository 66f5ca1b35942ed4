#include "jump_fsm/task_profile.h"

namespace jump::fsm {

const char* taskClassName(TaskClass task_class) {
  switch (task_class) {
    case TaskClass::kFlipOntoDesk: return "flip_onto_desk";
    case TaskClass::kFlipOverObstacle: return "flip_over_obstacle";
    case TaskClass::kFlip: return "flip";
    case TaskClass::kJumpOntoDesk: return "jump_onto_desk";
    case TaskClass::kJumpOverObstacle: return "jump_over_obstacle";
    case TaskClass::kSideJumpOverObstacle: return "side_jump_over_obstacle";
    case TaskClass::kJumpUnderBar: return "jump_under_bar";
    case TaskClass::kJump: return "jump";
  }
  return "jump";
}

TaskClass classifyTask(const JumpTask& task) {
  bool ground_obstacle = false, bar = false;
  for (int i = 0; i < task.num_obstacles && i < kMaxObstacles; ++i) {
    ground_obstacle = ground_obstacle || task.obstacles[i].kind == Obstacle::Kind::kGround;
    bar = bar || task.obstacles[i].kind == Obstacle::Kind::kAerial;
  }
  const bool desk = task.landing_height > 0;
  if (isFlip(task.family)) {
    if (desk) return TaskClass::kFlipOntoDesk;
    return ground_obstacle ? TaskClass::kFlipOverObstacle : TaskClass::kFlip;
  }
  if (desk) return TaskClass::kJumpOntoDesk;
  if (ground_obstacle) {
    const bool sagittal = task.family == JumpFamily::kFrontJump || task.family == JumpFamily::kRearJump;
    return sagittal ? TaskClass::kJumpOverObstacle : TaskClass::kSideJumpOverObstacle;
  }
  return bar ? TaskClass::kJumpUnderBar : TaskClass::kJump;
}

TaskProfiles defaultTaskProfiles() {
  TaskProfiles profiles{};
  for (TaskClass flip : {TaskClass::kFlipOntoDesk, TaskClass::kFlipOverObstacle, TaskClass::kFlip})
    profiles[static_cast<int>(flip)].use_plan_flight = false;
  return profiles;
}

}  // namespace jump::fsm
