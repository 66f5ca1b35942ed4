#include "stop_run.h"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "jump_ctrl/controller_process.h"
#include "jump_sim/fsm_loop_controller.h"
#include "jump_sim/mujoco_bridge.h"
#include "jump_sim/mujoco_plant.h"

namespace jump::sim::stoptest {

const char* phaseName(StopPhase p) {
  switch (p) {
    case StopPhase::kNone: return "none";
    case StopPhase::kBlend: return "blend";
    case StopPhase::kStance: return "stance";
    case StopPhase::kFlight: return "flight";
    case StopPhase::kLanding: return "landing";
  }
  return "?";
}

const char* policyName(StopPolicy p) {
  switch (p) {
    case StopPolicy::kShipped: return "shipped (stop command)";
    case StopPolicy::kDampingAtOnce: return "damping at once";
    case StopPolicy::kPassiveAtOnce: return "passive at once";
  }
  return "?";
}

namespace {

// The MuJoCo bridge with one read failure on request: a back-end fault at a chosen tick.
class FaultableBridge final : public RobotBridge {
 public:
  explicit FaultableBridge(RobotBridge& inner) : inner_(inner) {}
  std::string name() const override { return inner_.name(); }
  bool read(RobotSensors* s) override {
    const bool ok = inner_.read(s);
    if (!fail_next_) return ok;
    fail_next_ = false;
    return false;
  }
  void write(const JointCommands& c) override { inner_.write(c); }
  void advance(double dt) override { inner_.advance(dt); }
  void failNextRead() { fail_next_ = true; }

 private:
  RobotBridge& inner_;
  bool fail_next_ = false;
};

struct StatusWatch {
  void on(const lcm::ReceiveBuffer*, const std::string&, const jump_status_lcmt* m) {
    if (m->fsm_state_name == "JUMP" && !m->stop_latched.empty()) latched = true;
  }
  bool latched = false;
};

bool phaseReached(StopPhase phase, const fsm::JumpStatus& s, const fsm::ControllerConfig& c, const Trajectory& plan) {
  if (s.state != fsm::FsmStateName::kJump) return false;
  const double tau = s.stage_time - c.blend_duration;  // trajectory time since its first frame
  const double t0 = plan.frames.front().t;
  const double takeoff = plan.info.takeoff_time - t0, touchdown = plan.info.touchdown_time - t0;
  using fsm::JumpStage;
  switch (phase) {
    case StopPhase::kNone: return false;
    case StopPhase::kBlend: return s.stage == JumpStage::kBlend && s.stage_time >= 0.5 * c.blend_duration;
    case StopPhase::kStance: return s.stage == JumpStage::kStance && tau >= 0.5 * takeoff;
    case StopPhase::kFlight:
      return (s.stage == JumpStage::kFlight || s.stage == JumpStage::kUntuck) && tau >= 0.5 * (takeoff + touchdown);
    case StopPhase::kLanding:
      return (s.stage == JumpStage::kLanding || s.stage == JumpStage::kSettle) && s.stage_time >= s.touchdown_time + 0.03;
  }
  return false;
}

void publishMode(lcm::LCM& lcm, const fsm::ProcessConfig& pc, fsm::ControlMode mode) {
  fsm_command_lcmt m{};
  m.timestamp_us = fsm::wallMicros();
  m.sequence = 1;  // a stop passes the sequence filter whatever its number
  m.control_mode = static_cast<int32_t>(mode);
  lcm.publish(pc.channels.fsm_command, &m);
}

}  // namespace

StopOutcome runStopDuringJump(const RobotModel& robot, const SimConfig& sim, const JumpTask& task,
                              const Trajectory& plan, const StopRunOptions& o) {
  auto plant = std::make_shared<MujocoPlant>(robot, sim, &task);
  std::unique_ptr<RobotBridge> mujoco = makeMujocoBridge(plant);
  FaultableBridge bridge(*mujoco);
  const TrajectoryLibrary library = singleEntryLibrary(task, plan, robot, "plan");
  fsm::ControllerConfig cc = fsm::loadControllerConfig(fsm::defaultControllerConfigPath());
  cc.allow_uncertified = true;  // a one-entry library of a stored plan
  fsm::JumpController ctrl(robot, cc, &library);
  fsm::ProcessConfig pc = fsm::loadProcessConfig(fsm::defaultProcessConfigPath());
  pc.realtime = false;
  lcm::LCM lcm("memq://");
  if (!lcm.good()) throw std::runtime_error("memq:// LCM not available");
  fsm::ControllerProcess process(lcm, bridge, ctrl, pc, fsm::CommandPolicy::insecure());
  StatusWatch watch;
  lcm.subscribe(pc.channels.jump_status, &StatusWatch::on, &watch);
  std::string why;
  if (!ctrl.requestControlMode(fsm::ControlMode::kStandUp, &why)) throw std::runtime_error(why);
  process.scheduleJump(task);  // as jump_ctrl --jump-preset: requested at the first standing tick

  StopOutcome out;
  out.weight = robot.mass * 9.81;
  const double max_time = 20.0;  // s of robot time: a bound, the run ends well before
  double measure_from = -1;      // plant time the measurement starts (the stop, or the jump start)
  bool passive_pending = false;
  int onsets_before = 0;
  PlantState st;
  while (plant->time() < max_time) {
    process.step();
    if (passive_pending) {  // the fault went through last tick: limp now
      publishMode(lcm, pc, fsm::ControlMode::kPassive);
      passive_pending = false;
    }
    const fsm::JumpStatus s = ctrl.status();
    if (measure_from < 0) {
      const bool start = o.phase == StopPhase::kNone ? s.state == fsm::FsmStateName::kJump
                                                     : phaseReached(o.phase, s, cc, plan);
      if (!start) continue;
      measure_from = plant->time();
      onsets_before = plant->contactOnsetCount();
      if (o.phase != StopPhase::kNone) {
        out.stop_sent = true;
        out.stop_time = s.stage_time;
        out.stage_at_stop = fsm::jumpStageName(s.stage);
        switch (o.policy) {
          case StopPolicy::kShipped: publishMode(lcm, pc, o.stop_mode); break;
          case StopPolicy::kDampingAtOnce: bridge.failNextRead(); break;
          case StopPolicy::kPassiveAtOnce:
            bridge.failNextRead();
            passive_pending = true;
            break;
        }
      }
      continue;
    }
    if (s.state == fsm::FsmStateName::kPassive) out.passive_seen = true;
    plant->state(&st);
    double fz = 0;
    for (const ContactPoint& c : plant->contacts()) {
      fz += c.force_W.z();
      if (!c.is_foot) out.max_non_foot_force = std::max(out.max_non_foot_force, c.force_W.norm());
    }
    out.max_ground_force = std::max(out.max_ground_force, fz);
    const int onsets = plant->contactOnsetCount();
    if (onsets > onsets_before && out.first_forbidden_time < 0 && onsets_before < MujocoPlant::kMaxContactOnsets) {
      const ContactOnset& first = plant->contactOnset(onsets_before);
      out.first_forbidden = plant->contactOnsetName(first);
      out.first_forbidden_time = first.time - measure_from;
      out.first_forbidden_speed = st.base_vel_W.norm();
    }
    out.forbidden_contacts = onsets - onsets_before;
    // Landed: the jump state's own end (landed, settled, its standing check passed), with nothing but the feet
    // having touched anything since the stop.
    if (out.rest_time < 0 && s.jumps_completed >= 1 && out.forbidden_contacts == 0) {
      out.rest_time = plant->time() - measure_from;
      out.rest_speed = st.base_vel_W.norm();
    }
    if (plant->time() - measure_from >= o.time_after_stop) break;
  }
  lcm.handleTimeout(0);  // the last status messages
  const fsm::JumpStatus s = ctrl.status();
  out.stop_latched_reported = watch.latched;
  out.final_state = fsm::fsmStateName(s.state);
  out.fault = s.fault;
  out.jumps_completed = s.jumps_completed;
  plant->state(&st);
  out.final_height = st.base_pos_W.z();
  const double up_z = st.base_quat.toRotationMatrix()(2, 2);
  out.final_tilt = std::acos(std::max(-1.0, std::min(1.0, up_z)));
  return out;
}

}  // namespace jump::sim::stoptest
