#include "jump_fsm/jump_controller.h"

#include <cmath>

#include "jump_fsm/control_fsm.h"
#include "jump_fsm/jump_request.h"

namespace jump::fsm {

struct JumpController::Impl {
  Impl(const RobotModel& m, const ControllerConfig& c, const TrajectoryLibrary* lib)
      : model(m), config(c), library(lib), legs(model, config), estimator(model, config), fsm(&data) {
    data.model = &model;
    data.config = &config;
    data.library = library;
    data.legController = &legs;
    data.stateEstimator = &estimator;
    data.dt = 1.0 / config.control_rate_hz;
    fsm.initialize();
  }

  void refuse(uint32_t sequence, const std::string& reason, std::string* why) {
    last_refusal.assign(reason);
    refused_sequence = sequence;
    ++requests_refused;
    if (why) *why = reason;
  }

  // Sequence bookkeeping, then the task and the robot: false (refused, with *why) when no jump may start.
  bool admit(const JumpTask& task, uint32_t sequence, std::string* why) {
    // Sequence numbers only grow: a stale or repeated one is dropped before anything else is looked at.
    if (sequence <= last_sequence_seen) {
      refuse(sequence, "stale or repeated sequence number " + std::to_string(sequence) + " (last " +
                           std::to_string(last_sequence_seen) + ")", why);
      return false;
    }
    last_sequence_seen = sequence;
    return ready(task, sequence, why);
  }

  // The task within the limits, nothing pending or in flight, the robot standing still in BalanceStand.
  bool ready(const JumpTask& task, uint32_t sequence, std::string* why) {
    const std::string invalid = checkJumpTask(config, task);
    if (!invalid.empty()) return refuse(sequence, invalid, why), false;
    if (data.jump.pending || data.jump.active || fsm.currentStateName() == FsmStateName::kJump)
      return refuse(sequence, "jump already pending or in progress", why), false;
    if (fsm.currentStateName() != FsmStateName::kBalanceStand || fsm.operatingMode() != OperatingMode::kNormal)
      return refuse(sequence, std::string("not standing: state ") + fsmStateName(fsm.currentStateName()), why), false;
    const double since = data.report.standing_since;
    if (!data.report.standing || since < 0 || time - since < config.standing_min_time)
      return refuse(sequence, "not standing still yet (balance_stand check)", why), false;
    return true;
  }

  // The FSM enters the jump state with `sel` at the next tick.
  void start(const JumpTask& task, uint32_t sequence, const Selection& sel) {
    data.jump.pending = true;
    data.jump.active = false;
    data.jump.task = task;
    data.jump.sequence = sequence;
    data.jump.selection = sel;
    data.desiredMode = ControlMode::kJump;
    accepted_sequence = sequence;
    selected_entry = sel.entry;
    selection_distance = sel.distance;
    ++requests_accepted;
  }

  const RobotModel model;
  const ControllerConfig config;
  const TrajectoryLibrary* library;
  LegController legs;
  StateEstimator estimator;
  ControlFSMData data;
  ControlFSM fsm;
  ControllerData out;
  double time = 0;
  uint64_t ticks = 0;
  uint32_t last_sequence_seen = 0;
  uint32_t accepted_sequence = 0;
  uint32_t refused_sequence = 0;
  uint32_t requests_accepted = 0;
  uint32_t requests_refused = 0;
  FixedString<160> last_refusal;
  const LibraryEntry* selected_entry = nullptr;
  double selection_distance = 0;
};

JumpController::JumpController(const RobotModel& model, const ControllerConfig& config, const TrajectoryLibrary* library) {
  const std::string problems = validateControllerConfig(config);
  if (!problems.empty()) throw ConfigError("invalid controller config: " + problems);
  impl_ = std::make_unique<Impl>(model, config, library);
}

JumpController::~JumpController() = default;

const ControllerConfig& JumpController::config() const { return impl_->config; }
const RobotModel& JumpController::model() const { return impl_->model; }
const TrajectoryLibrary* JumpController::library() const { return impl_->library; }
double JumpController::dt() const { return impl_->data.dt; }
const ControllerData& JumpController::data() const { return impl_->out; }

void JumpController::runOnce(const RobotSensors& sensors, JointCommands* commands, bool sensors_ok) {
  Impl& m = *impl_;
  m.time = sensors.time;
  m.data.time = sensors.time;
  ++m.ticks;
  m.legs.updateData(sensors);
  m.estimator.update(sensors, m.legs);
  m.fsm.runFSM(sensors, sensors_ok, commands);
  if (m.data.report.refusal_new) {
    m.last_refusal.assign(m.data.report.refusal.c_str());
    m.refused_sequence = m.data.jump.sequence;
    m.data.report.refusal_new = false;
  }
  if (m.fsm.currentStateName() != FsmStateName::kBalanceStand) m.data.report.standing = false;
  // Views for publishers.
  ControllerData& o = m.out;
  o.legData = m.legs.datas;
  o.legCommand = m.legs.commands;
  o.jointCommands = *commands;
  o.stateEstimate = m.estimator.estimate();
  for (int i = 0; i < kNumJoints; ++i) {
    const double t = jointPdTorque(commands->tau_ff[i], commands->kp[i], commands->kd[i], commands->q_des[i], sensors.q[i],
                                   commands->qd_des[i], sensors.qd[i]);
    const double lim = m.model.tau_max[i % kJointsPerLeg];
    o.tauCommandEstimate[i] = std::isfinite(t) ? std::max(-lim, std::min(lim, t)) : 0.0;
  }
}

bool JumpController::requestControlMode(ControlMode mode, std::string* why) {
  Impl& m = *impl_;
  if (mode == ControlMode::kJump) {
    if (why) *why = "jump mode is entered through a jump command (requestJump)";
    return false;
  }
  const char* reason = "";
  if (!transitionAllowed(m.fsm.currentStateName(), mode, &reason)) {
    if (why) *why = reason;
    return false;
  }
  // Any other mode cancels an accepted jump that has not started (a pending flag left behind would refuse
  // every later jump as "already pending").
  m.data.jump.pending = false;
  m.data.desiredMode = mode;
  return true;
}

bool JumpController::requestJump(const JumpTask& task, uint32_t sequence, std::string* why) {
  Impl& m = *impl_;
  if (!m.admit(task, sequence, why)) return false;
  Selection sel;
  const std::string no_entry = selectJumpEntry(m.config, m.model, m.library, task, &sel);
  if (!no_entry.empty()) return m.refuse(sequence, no_entry, why), false;
  m.start(task, sequence, sel);
  if (why) why->clear();
  return true;
}

bool JumpController::admitOnlineJump(const JumpTask& task, uint32_t sequence, std::string* why) {
  if (!impl_->admit(task, sequence, why)) return false;
  if (why) why->clear();
  return true;
}

bool JumpController::playPlannedJump(const JumpTask& task, uint32_t sequence, const Trajectory* trajectory,
                                     const LibraryEntry* entry, std::string* why) {
  Impl& m = *impl_;
  if (!m.ready(task, sequence, why)) return false;
  Selection sel;
  sel.ok = trajectory != nullptr;
  sel.entry = entry;
  sel.trajectory = trajectory;
  if (!sel.ok) return m.refuse(sequence, "no planned trajectory", why), false;
  m.start(task, sequence, sel);
  if (why) why->clear();
  return true;
}

bool JumpController::rejectJump(uint32_t sequence, const std::string& reason, std::string* why) {
  Impl& m = *impl_;
  if (sequence <= m.last_sequence_seen) {
    m.refuse(sequence, "stale or repeated sequence number " + std::to_string(sequence) + " (last " +
                           std::to_string(m.last_sequence_seen) + ")", why);
    return false;
  }
  m.last_sequence_seen = sequence;
  m.refuse(sequence, reason, why);
  return false;
}

JumpStatus JumpController::status() const {
  const Impl& m = *impl_;
  JumpStatus s;
  s.time = m.time;
  s.ticks = m.ticks;
  s.control_mode = m.data.desiredMode;
  s.state = m.fsm.currentStateName();
  s.operating_mode = m.fsm.operatingMode();
  s.stage = m.data.report.stage;
  s.stage_time = s.state == FsmStateName::kJump ? m.data.report.stage_time : 0.0;
  s.accepted_sequence = m.accepted_sequence;
  s.last_sequence_seen = m.last_sequence_seen;
  s.refused_sequence = m.refused_sequence;
  s.last_refusal = m.last_refusal.c_str();
  s.fault = m.data.report.fault.c_str();
  s.selected_entry = m.selected_entry ? m.selected_entry->id : std::string();
  s.selection_distance = m.selection_distance;
  s.touchdown_detected = m.data.report.touchdown_detected;
  s.touchdown_time = m.data.report.touchdown_time;
  s.planned_touchdown_time = m.data.report.planned_touchdown_time;
  s.jumps_completed = m.data.report.jumps_completed;
  s.requests_accepted = m.requests_accepted;
  s.requests_refused = m.requests_refused;
  s.standing = m.data.report.standing;
  if (const ControlMode* stop = m.fsm.latchedStop()) s.stop_latched = controlModeName(*stop);  // control_fsm.cpp
  return s;
}

long runControlLoop(RobotBridge& bridge, JumpController& controller, double dt, long ticks, const std::atomic<bool>* stop) {
  RobotSensors sensors;
  JointCommands commands;
  long n = 0;
  while ((ticks < 0 || n < ticks) && !(stop && stop->load())) {
    const bool ok = bridge.read(&sensors);
    controller.runOnce(sensors, &commands, ok);
    bridge.write(commands);
    bridge.advance(dt);
    ++n;
  }
  return n;
}

}  // namespace jump::fsm
