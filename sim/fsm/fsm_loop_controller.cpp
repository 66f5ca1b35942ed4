#include "jump_sim/fsm_loop_controller.h"

#include "jump_fsm/controller_config.h"
#include "jump_fsm/jump_controller.h"
#include "jump_fsm/jump_request.h"

namespace jump::sim {
namespace {

class FsmLoopController final : public LoopController {
 public:
  FsmLoopController(const RobotModel& robot, const fsm::ControllerConfig& config, const TrajectoryLibrary* library)
      : ctrl_(robot, config, library) {}

  std::string name() const override { return "fsm"; }
  double dt() const override { return ctrl_.dt(); }

  void tick(const RobotSensors& sensors, bool ok, JointCommands* commands) override {
    ctrl_.runOnce(sensors, commands, ok);
    status_ = ctrl_.status();
    if (status_.stage == fsm::JumpStage::kStance && plan_start_ < 0) plan_start_ = sensors.time;
  }
  bool standUp(std::string* why) override { return ctrl_.requestControlMode(fsm::ControlMode::kStandUp, why); }
  bool readyToJump() const override {
    return status_.state == fsm::FsmStateName::kBalanceStand && status_.standing;
  }
  bool requestJump(const JumpTask& task, std::string* why) override {
    plan_start_ = -1;
    jumps_before_ = status_.jumps_completed;
    requested_ = ctrl_.requestJump(task, ++sequence_, why);
    return requested_;
  }
  LoopStage stage() const override {
    if (status_.state == fsm::FsmStateName::kDamping || !status_.fault.empty()) return LoopStage::kFault;
    if (status_.state == fsm::FsmStateName::kJump) return LoopStage::kJumping;
    if (requested_ && status_.jumps_completed > jumps_before_) return LoopStage::kLanded;
    if (requested_) return LoopStage::kJumping;  // accepted, starts at the next tick
    return LoopStage::kStanding;
  }
  std::string fault() const override { return status_.fault; }
  std::string detail() const override { return fsm::jumpStageName(status_.stage); }
  double touchdownTime() const override { return status_.touchdown_detected ? status_.touchdown_time : -1; }
  double planStartTime() const override { return plan_start_; }

 private:
  fsm::JumpController ctrl_;
  fsm::JumpStatus status_;
  uint32_t sequence_ = 0, jumps_before_ = 0;
  bool requested_ = false;
  double plan_start_ = -1;
};

}  // namespace

std::unique_ptr<LoopController> makeFsmController(const RobotModel& robot, const std::string& path,
                                                  const TrajectoryLibrary* library, bool allow_uncertified,
                                                  const ControllerConfigEdit& edit) {
  fsm::ControllerConfig config = fsm::loadControllerConfig(path.empty() ? fsm::defaultControllerConfigPath() : path);
  if (allow_uncertified) config.allow_uncertified = true;
  if (edit) {
    edit(&config);
    const std::string problems = fsm::validateControllerConfig(config);
    if (!problems.empty()) throw ConfigError("edited controller config: " + problems);
  }
  return std::make_unique<FsmLoopController>(robot, config, library);
}

namespace {
// Owns its one-entry library (declared first: it must outlive the controller).
class OwningFsmController final : public LoopController {
 public:
  OwningFsmController(const RobotModel& robot, const std::string& path, const JumpTask& task, const Trajectory& traj,
                      const ControllerConfigEdit& edit)
      : library_(singleEntryLibrary(task, traj, robot)),
        inner_(makeFsmController(robot, path, &library_, true, edit)) {}
  std::string name() const override { return inner_->name(); }
  double dt() const override { return inner_->dt(); }
  void tick(const RobotSensors& s, bool ok, JointCommands* c) override { inner_->tick(s, ok, c); }
  bool standUp(std::string* why) override { return inner_->standUp(why); }
  bool readyToJump() const override { return inner_->readyToJump(); }
  bool requestJump(const JumpTask& task, std::string* why) override { return inner_->requestJump(task, why); }
  LoopStage stage() const override { return inner_->stage(); }
  std::string fault() const override { return inner_->fault(); }
  std::string detail() const override { return inner_->detail(); }
  double touchdownTime() const override { return inner_->touchdownTime(); }
  double planStartTime() const override { return inner_->planStartTime(); }

 private:
  TrajectoryLibrary library_;
  std::unique_ptr<LoopController> inner_;
};
}  // namespace

std::string selectAsTheController(const RobotModel& robot, const std::string& controller_config_path,
                                  const TrajectoryLibrary& library, const JumpTask& task, bool allow_uncertified,
                                  Selection* selection) {
  fsm::ControllerConfig config = fsm::loadControllerConfig(
      controller_config_path.empty() ? fsm::defaultControllerConfigPath() : controller_config_path);
  if (allow_uncertified) config.allow_uncertified = true;
  return fsm::selectJumpEntry(config, robot, &library, task, selection);
}

std::unique_ptr<LoopController> makeFsmControllerForTrajectory(const RobotModel& robot, const std::string& path,
                                                               const JumpTask& task, const Trajectory& trajectory,
                                                               const ControllerConfigEdit& edit) {
  return std::make_unique<OwningFsmController>(robot, path, task, trajectory, edit);
}

TrajectoryLibrary singleEntryLibrary(const JumpTask& task, const Trajectory& trajectory, const RobotModel& robot,
                                     const std::string& id) {
  LibraryEntry e;
  e.id = id;
  e.task = task;
  e.file = id + ".traj";
  e.feasible = true;
  e.pos_d = task.targetPosition(robot);
  e.rpy_d = task.targetRpy();
  e.optimal_3phase_time = Vec3(0, trajectory.info.takeoff_time, trajectory.info.touchdown_time);
  return TrajectoryLibrary::fromEntries({e}, {trajectory});
}

}  // namespace jump::sim
