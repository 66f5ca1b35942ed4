#include "jump_sim/jump_run.h"

#include <chrono>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "jump_sim/jump_events.h"
#include "jump_sim/jump_judge.h"
#include "jump_sim/mujoco_bridge.h"

namespace jump::sim {
namespace {

// A landed or standing stage counts only this long after the request: on the request's own tick the
// controller still reports the stand it jumps from.
constexpr double kLandedAfterRequest = 0.05;  // s

void recordSample(const PlantState& st, const JointCommands& cmd, double rotation, LoopStage stage, RunLog* log) {
  RunSample s;
  s.t = st.time;
  s.pos_W = st.base_pos_W;
  s.quat = st.base_quat;
  s.rotation = rotation;
  s.q = st.q;
  s.qd = st.qd;
  s.tau = st.tau;
  s.q_des = cmd.q_des;
  s.contact = st.foot_contact;
  s.foot_force_W = st.foot_force_W;
  s.foot_pos_W = st.foot_pos_W;
  s.com_W = st.com_W;
  s.stage = static_cast<int>(stage);
  log->samples.push_back(s);
}

// The run's sequence after the stand: request the jump once the controller is ready, wait for it to land,
// let it settle. step() returns false when the run is over (RunEnd says how).
class Sequencer {
 public:
  Sequencer(LoopController& controller, const JumpTask& task, const RunOptions& opt)
      : controller_(controller), task_(task), opt_(opt) {}

  bool step(double t, RunEnd* end) {
    const LoopStage stage = controller_.stage();
    if (stage == LoopStage::kFault) {
      const double plan_start = controller_.planStartTime();
      end->stop_reason = "controller fault: " + controller_.fault() + " (in " + controller_.detail() + " at " +
                         std::to_string(plan_start >= 0 ? t - plan_start : t) + " s)";
      end->fault = controller_.fault();
      return false;
    }
    if (!requested_ && t >= opt_.stand_time && !request(t, end)) return false;
    if (requested_ && !end->landed) {
      if (stage == LoopStage::kLanded || stage == LoopStage::kStanding) {
        if (t - request_time_ > kLandedAfterRequest) {
          end->landed = true;
          landed_time_ = t;
        }
      } else if (t - request_time_ > opt_.max_jump_time) {
        end->stop_reason =
            "controller did not finish the jump within " + std::to_string(opt_.max_jump_time) + " s";
        return false;
      }
    }
    return !(end->landed && t - landed_time_ >= opt_.settle_time);
  }

  std::string* why() { return &why_; }

 private:
  // A refusal while the controller is still settling is retried until max_ready_wait.
  bool request(double t, RunEnd* end) {
    if (ready_wait_start_ < 0) ready_wait_start_ = t;
    if (controller_.readyToJump() && controller_.requestJump(task_, &why_)) {
      requested_ = true;
      request_time_ = t;
    } else if (t - ready_wait_start_ > opt_.max_ready_wait) {
      end->stop_reason = why_.empty() ? "controller never ready to jump" : "jump refused: " + why_;
      return false;
    }
    return true;
  }

  LoopController& controller_;
  const JumpTask& task_;
  const RunOptions& opt_;
  std::string why_;
  bool requested_ = false;
  double request_time_ = -1, landed_time_ = -1, ready_wait_start_ = -1;
};

}  // namespace

JumpMetrics runClosedLoop(MujocoPlant& plant, LoopController& controller, const JumpTask& task,
                          const RunOptions& opt, RunLog* log) {
  JumpMetrics m;
  m.controller = controller.name();
  plant.resetToStand();
  std::shared_ptr<MujocoPlant> view(&plant, [](MujocoPlant*) {});
  auto bridge = makeMujocoBridge(view);
  const double dt = controller.dt();
  const auto wall0 = std::chrono::steady_clock::now();

  RobotSensors sensors;
  JointCommands cmd;
  PlantState st;
  Sequencer sequencer(controller, task, opt);
  controller.standUp(sequencer.why());
  JumpEventDetector events(task.family, dt);
  RunEnd end;
  double next_record = 0;
  for (;;) {
    const bool ok = bridge->read(&sensors);
    controller.tick(sensors, ok, &cmd);
    bridge->write(cmd);
    bridge->advance(dt);
    plant.state(&st);
    if (plant.failed()) {
      end.stop_reason = plant.error();
      break;
    }
    events.observe(plant, st, controller.planStartTime(), &m);
    if (log && opt.record_rate_hz > 0 && st.time + 1e-9 >= next_record) {
      next_record = st.time + 1.0 / opt.record_rate_hz;
      recordSample(st, cmd, events.rotation(), controller.stage(), log);
    }
    if (!sequencer.step(st.time, &end)) break;
  }
  m.fault = end.fault;
  end.faulted = controller.stage() == LoopStage::kFault;
  const auto wall1 = std::chrono::steady_clock::now();
  m.wall_time = std::chrono::duration<double>(wall1 - wall0).count();
  m.sim_time = plant.time();
  m.realtime_factor = m.wall_time > 0 ? m.sim_time / m.wall_time : 0;
  if (log) log->plan_start_time = controller.planStartTime();
  if (opt.plan) comparePlan(*opt.plan, events.axis(), &m);
  judgeRun(plant, task, opt, st, events.axis(), events.rotation(), end, &m);
  return m;
}

std::string metricsJson(const JumpMetrics& m) {
  // nlohmann-json: NaN and infinities come out as null, strings escaped (geom names, failure text).
  using Json = nlohmann::ordered_json;
  auto vec = [](const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); };
  Json j;
  j["success"] = m.success;
  j["success_tight"] = m.success_tight;
  j["landing_position_error_m"] = m.landing_position_error_m;
  j["landing_orientation_error_rad"] = m.landing_orientation_error_rad;
  j["non_foot_contacts"] = m.non_foot_contacts;
  j["non_foot_contact_geoms"] = m.non_foot_contact_geoms;
  j["stood_after"] = m.stood_after;
  j["peak_torque_nm"] = m.peak_torque_nm;
  j["realtime_factor"] = m.realtime_factor;
  j["jumped"] = m.jumped;
  j["controller"] = m.controller;
  j["failure"] = m.failure;
  j["fault"] = m.fault;
  j["sim_time_s"] = m.sim_time;
  j["wall_time_s"] = m.wall_time;
  j["takeoff_time_s"] = m.takeoff_time;
  j["planned_takeoff_time_s"] = m.planned_takeoff_time;
  j["touchdown_time_s"] = m.touchdown_time;
  j["planned_touchdown_time_s"] = m.planned_touchdown_time;
  j["takeoff_com_vel_W"] = vec(m.takeoff_com_vel_W);
  j["planned_takeoff_vel_W"] = vec(m.planned_takeoff_vel_W);
  j["takeoff_rate"] = m.takeoff_rate;
  j["planned_takeoff_rate"] = m.planned_takeoff_rate;
  j["takeoff_angular_momentum"] = m.takeoff_angular_momentum;
  j["flight_max_rate"] = m.flight_max_rate;
  j["touchdown_rotation"] = m.touchdown_rotation;
  j["planned_touchdown_rotation"] = m.planned_touchdown_rotation;
  j["touchdown_com_vel_W"] = vec(m.touchdown_com_vel_W);
  j["takeoff_body_vel_W"] = vec(m.takeoff_body_vel_W);
  j["takeoff_pos_W"] = vec(m.takeoff_pos_W);
  j["planned_takeoff_pos_W"] = vec(m.planned_takeoff_pos_W);
  j["touchdown_pos_W"] = vec(m.touchdown_pos_W);
  j["planned_touchdown_pos_W"] = vec(m.planned_touchdown_pos_W);
  j["rotation"] = m.rotation;
  j["final_pos_W"] = vec(m.final_pos_W);
  j["target_pos_W"] = vec(m.target_pos_W);
  j["max_stance_slip_m"] = m.max_stance_slip_m;
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace jump::sim
