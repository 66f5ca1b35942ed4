#include "jump_cheetah/optimal_jump_core.h"

#include <cmath>
#include <cstdlib>
#include <optional>

#include "jump/robot_bridge.h"
#include "jump/robot_model.h"
#include "jump/trajectory_library.h"
#include "jump_fsm/controller_config.h"
#include "jump_fsm/fsm_state_balance_stand.h"
#include "jump_fsm/fsm_state_jump.h"
#include "jump_fsm/jump_request.h"

namespace jump::cheetah {

const char* adapterStatusName(AdapterStatus s) {
  switch (s) {
    case AdapterStatus::kIdle: return "idle";
    case AdapterStatus::kRunning: return "running";
    case AdapterStatus::kCompleted: return "completed";
    case AdapterStatus::kRefused: return "refused";
    case AdapterStatus::kFault: return "fault";
  }
  return "?";
}

namespace {

RobotModel loadModel(const OptimalJumpCore::Options& o) {
  if (o.model != nullptr) return *o.model;
  return loadRobotModel(o.robot_config.empty() ? defaultRobotConfigPath() : o.robot_config);
}

// The config, its control rate set to the host's (Cheetah's controller_dt) when one is given: the filters
// and clocks that read control_rate_hz then run at the rate the state is really called.
fsm::ControllerConfig loadConfig(const OptimalJumpCore::Options& o) {
  fsm::ControllerConfig c = o.config != nullptr ? *o.config
                                                : fsm::loadControllerConfig(o.controller_config.empty()
                                                                                ? fsm::defaultControllerConfigPath()
                                                                                : o.controller_config);
  if (o.dt > 0) c.control_rate_hz = 1.0 / o.dt;
  return c;
}

std::string libraryDir(const OptimalJumpCore::Options& o) {
  if (!o.library_dir.empty()) return o.library_dir;
  const char* env = std::getenv("JUMP_LIBRARY_DIR");
  return env != nullptr ? env : "";
}

}  // namespace

struct OptimalJumpCore::Impl {
  explicit Impl(const Options& o)
      : model(loadModel(o)),
        config(loadConfig(o)),
        legs(model, config),
        estimator(model, config),
        jump(&data),
        use_body_position(o.use_body_position) {
    const std::string problems = fsm::validateControllerConfig(config);
    if (!problems.empty()) throw ConfigError("invalid controller config: " + problems);
    if (o.library != nullptr) {
      library = o.library;
    } else {
      const std::string dir = libraryDir(o);
      if (!dir.empty()) {
        IndexLoadReport report;
        owned_library.emplace(TrajectoryLibrary::load(dir, model, &report));
        library = &*owned_library;
      }
    }
    data.model = &model;
    data.config = &config;
    data.library = library;
    data.legController = &legs;
    data.stateEstimator = &estimator;
    data.dt = 1.0 / config.control_rate_hz;
  }

  void toSensors(const AdapterSensors& in) {
    s.time = in.time;
    for (int i = 0; i < kNumJoints; ++i) {
      s.q[i] = in.q[i];
      s.qd[i] = in.qd[i];
      s.tau_est[i] = in.tau_est[i];
    }
    s.orientation = Quat(in.orientation_wxyz[0], in.orientation_wxyz[1], in.orientation_wxyz[2], in.orientation_wxyz[3]);
    const double n = s.orientation.norm();
    if (std::isfinite(n) && n > 0.5) s.orientation.normalize();
    s.gyro_B = Vec3(in.omega_body[0], in.omega_body[1], in.omega_body[2]);
    s.accel_B = Vec3(in.accel_body[0], in.accel_body[1], in.accel_body[2]);
    s.has_body_position = use_body_position && in.has_position;
    s.pos_W = Vec3(in.position_world[0], in.position_world[1], in.position_world[2]);
    s.vel_W = Vec3(in.velocity_world[0], in.velocity_world[1], in.velocity_world[2]);
    s.motors_ok = true;
    data.time = in.time;
    legs.updateData(s);
    estimator.update(s, legs);
  }

  // Our ControlFSM's pre-run checks (control_fsm.cpp) for the jump state.
  bool preCheck(const char** why) const {
    for (int i = 0; i < kNumJoints; ++i) {
      if (!std::isfinite(s.q[i]) || !std::isfinite(s.qd[i]) || !std::isfinite(s.tau_est[i]))
        return *why = "joint sensor not finite", false;
      if (std::abs(s.qd[i]) > config.max_joint_speed_factor * model.qd_max[i % kJointsPerLeg])
        return *why = "joint speed far above its limit", false;
    }
    if (!s.orientation.coeffs().allFinite() || !s.gyro_B.allFinite() || s.orientation.norm() < 0.5)
      return *why = "IMU not finite", false;
    if (jump.checkOrientation && !jump.checkSafeOrientation(why)) return false;
    return true;
  }

  void fault(const char* why) {
    status = AdapterStatus::kFault;
    message.assign(why);
    if (active) jump.onExit();
    active = false;
  }

  const RobotModel model;
  const fsm::ControllerConfig config;
  std::optional<TrajectoryLibrary> owned_library;
  const TrajectoryLibrary* library = nullptr;
  fsm::LegController legs;
  fsm::StateEstimator estimator;
  fsm::ControlFSMData data;
  fsm::FSM_State_Jump jump;
  bool use_body_position;
  RobotSensors s;
  JointCommands out;
  bool selected = false;
  bool active = false;  // jump entered and not exited
  AdapterStatus status = AdapterStatus::kIdle;
  std::string message;
  std::string select_reason;  // why the last select() refused ("" = it did not)
  std::string entry_id;
};

OptimalJumpCore::OptimalJumpCore(const Options& options) : impl_(std::make_unique<Impl>(options)) {}
OptimalJumpCore::~OptimalJumpCore() = default;

double OptimalJumpCore::dt() const { return impl_->data.dt; }
bool OptimalJumpCore::hasLibrary() const { return impl_->library != nullptr && impl_->library->size() > 0; }
AdapterStatus OptimalJumpCore::status() const { return impl_->status; }
const char* OptimalJumpCore::message() const { return impl_->message.c_str(); }
const char* OptimalJumpCore::selectedEntry() const { return impl_->entry_id.c_str(); }
const char* OptimalJumpCore::stageName() const { return fsm::jumpStageName(impl_->jump.stage()); }

bool OptimalJumpCore::select(int family, double distance, double rotation, double landing_height, std::string* why) {
  Impl& m = *impl_;
  m.selected = false;
  m.select_reason.clear();
  m.data.jump = fsm::JumpRequest();
  if (family < 0 || family >= kNumFamilies) {
    m.select_reason = "unknown family " + std::to_string(family);
    if (why) *why = m.select_reason;
    return false;
  }
  JumpTask task = defaultTask(static_cast<JumpFamily>(family));
  task.distance = distance;
  task.rotation = rotation;
  task.landing_height = landing_height;
  std::string reason = fsm::checkJumpTask(m.config, task);
  Selection sel;
  if (reason.empty()) reason = fsm::selectJumpEntry(m.config, m.model, m.library, task, &sel);
  if (!reason.empty()) {
    m.select_reason = reason;
    if (why) *why = reason;
    return false;
  }
  m.data.jump.pending = true;
  m.data.jump.task = task;
  m.data.jump.selection = sel;
  m.entry_id = sel.entry->id;
  m.selected = true;
  if (why) why->clear();
  return true;
}

void OptimalJumpCore::enter(const AdapterSensors& sensors) {
  Impl& m = *impl_;
  m.toSensors(sensors);
  m.message.clear();
  m.data.report = fsm::FsmReport();
  m.data.desiredMode = fsm::ControlMode::kJump;
  if (!m.selected && !m.select_reason.empty()) {
    // The task was refused by select(): nothing to start, the stand is held.
    m.status = AdapterStatus::kRefused;
    m.message = m.select_reason;
    m.select_reason.clear();
    return;
  }
  if (!m.selected) m.data.jump = fsm::JumpRequest();  // never selected: the jump state refuses ("no trajectory selected")
  m.selected = false;  // one selection, one jump
  m.jump.onEnter();
  m.active = true;
  if (m.data.report.refusal_new) {
    m.status = AdapterStatus::kRefused;
    m.message.assign(m.data.report.refusal.c_str());
  } else {
    m.status = AdapterStatus::kRunning;
  }
}

void OptimalJumpCore::run(const AdapterSensors& sensors, AdapterCommand* command) {
  Impl& m = *impl_;
  m.toSensors(sensors);
  if (m.status == AdapterStatus::kRunning) {
    const char* why = "";
    if (!m.preCheck(&why)) {
      m.fault(why);
    } else if (m.jump.checkTransition() != fsm::FsmStateName::kJump) {
      // The jump state is done: landed and standing, or it asked for damping (with the reason).
      if (m.data.desiredMode == fsm::ControlMode::kDamping)
        m.fault(m.data.report.fault.empty() ? "jump state asked for damping" : m.data.report.fault.c_str());
      else
        m.status = AdapterStatus::kCompleted;
    } else {
      m.jump.run();
    }
  }
  if (m.status == AdapterStatus::kFault || m.status == AdapterStatus::kIdle) {
    m.legs.writeDamping(&m.out);
  } else {
    if (m.status != AdapterStatus::kRunning) {
      // Refused or completed: hold the stand until the Cheetah FSM switches state.
      fsm::commandStandPosture(&m.data, m.model.standJointVector(), m.config.stand_gains, 1.0);
    }
    if (!m.legs.updateCommand(&m.out)) {
      m.fault("controller produced a non-finite command");
      m.legs.writeDamping(&m.out);
    }
  }
  for (int i = 0; i < kNumJoints; ++i) {
    command->q_des[i] = m.out.q_des[i];
    command->qd_des[i] = m.out.qd_des[i];
    command->kp[i] = m.out.kp[i];
    command->kd[i] = m.out.kd[i];
    command->tau_ff[i] = m.out.tau_ff[i];
  }
}

void OptimalJumpCore::exit() {
  Impl& m = *impl_;
  if (m.active) m.jump.onExit();
  m.active = false;
  if (m.status == AdapterStatus::kRunning) m.status = AdapterStatus::kIdle;
}

}  // namespace jump::cheetah
