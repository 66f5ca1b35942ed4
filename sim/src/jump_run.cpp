#include "jump_sim/jump_run.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "jump/rotation.h"
#include "jump_sim/mujoco_bridge.h"

namespace jump::sim {
namespace {

// Index of the world axis a family rotates about: x (roll) for frontal, z for the spin, else y.
int rotationAxis(JumpFamily f) {
  if (f == JumpFamily::kYawSpin) return 2;
  return isFrontal(f) ? 0 : 1;
}

// Counts the plant's forbidden-contact onsets since the last call (non-foot geom on anything, self contact, foot on
// an obstacle; the plan keeps its feet 3 cm clear of every obstacle, the ground and the desk are fine) and names
// each new pair once.
void readContactOnsets(const MujocoPlant& plant, int* seen, JumpMetrics* m) {
  const int count = plant.contactOnsetCount();
  for (int i = *seen; i < count; ++i) {
    ++m->non_foot_contacts;
    if (i >= MujocoPlant::kMaxContactOnsets) continue;
    const std::string name = plant.contactOnsetName(plant.contactOnset(i));
    bool listed = false;
    for (const auto& g : m->non_foot_contact_geoms) listed = listed || g == name;
    if (!listed) m->non_foot_contact_geoms.push_back(name);
  }
  *seen = count;
}

}  // namespace

JumpMetrics runClosedLoop(MujocoPlant& plant, LoopController& controller, const JumpTask& task,
                          const RunOptions& opt, RunLog* log) {
  JumpMetrics m;
  m.controller = controller.name();
  plant.resetToStand();
  std::shared_ptr<MujocoPlant> view(&plant, [](MujocoPlant*) {});
  auto bridge = makeMujocoBridge(view);
  const RobotModel& robot = plant.robot();
  const int axis = rotationAxis(task.family);
  const double dt = controller.dt();
  const auto wall0 = std::chrono::steady_clock::now();

  RobotSensors sensors;
  JointCommands cmd;
  PlantState st;
  std::string why;
  controller.standUp(&why);
  bool requested = false, landed = false;
  double request_time = -1, landed_time = -1, ready_wait_start = -1;
  double rotation = 0;
  double next_record = 0;
  bool airborne = false, touched = false;
  double airborne_since = -1;
  int seen_onsets = 0;  // plant contact onsets already counted
  std::array<double, kNumLegs> stance_slip{};
  std::string stop_reason;

  for (long tick = 0;; ++tick) {
    const bool ok = bridge->read(&sensors);
    controller.tick(sensors, ok, &cmd);
    bridge->write(cmd);
    bridge->advance(dt);
    plant.state(&st);
    const double t = st.time;
    if (plant.failed()) {
      stop_reason = plant.error();
      break;
    }
    // Continuous rotation about the family's axis from the world angular velocity.
    const Vec3 omega_W = st.base_quat * st.omega_B;
    rotation += omega_W[axis] * dt;
    for (int i = 0; i < kNumJoints; ++i) m.peak_torque_nm = std::max(m.peak_torque_nm, std::abs(st.tau[i]));
    // Forbidden contacts, latched by the plant at every physics step (a touch between two ticks counts).
    readContactOnsets(plant, &seen_onsets, &m);
    // Jump events, measured from the plant.
    const double plan_start = controller.planStartTime();
    int feet_down = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) feet_down += st.foot_contact[leg] ? 1 : 0;
    if (plan_start >= 0 && !airborne) {
      // Slip: the foot's material point at the contact sliding over the ground (rolling is not slip).
      for (int leg = 0; leg < kNumLegs; ++leg) {
        if (st.foot_contact[leg]) {
          stance_slip[leg] += st.foot_slip_speed[leg] * dt;
          m.max_stance_slip_m = std::max(m.max_stance_slip_m, stance_slip[leg]);
        }
      }
      if (feet_down == 0) {
        if (airborne_since < 0) {
          airborne_since = t;
          m.takeoff_com_vel_W = st.com_vel_W;
          m.takeoff_body_vel_W = st.base_vel_W;
          m.takeoff_pos_W = st.base_pos_W;
          m.takeoff_rate = omega_W[axis];
          m.takeoff_angular_momentum = st.angular_momentum_W[axis];
        }
        if (t - airborne_since > 0.01) {
          airborne = true;
          m.jumped = true;
          m.takeoff_time = airborne_since - plan_start;
        }
      } else {
        airborne_since = -1;
      }
    }
    if (airborne && !touched) {
      m.flight_max_rate = std::max(m.flight_max_rate, std::abs(omega_W[axis]));
      if (feet_down > 0 || st.non_foot_contact_count > 0) {
        touched = true;
        m.touchdown_time = t - plan_start;
        m.touchdown_rotation = rotation;
        m.touchdown_com_vel_W = st.com_vel_W;
        m.touchdown_pos_W = st.base_pos_W;
      }
    }
    if (log && opt.record_rate_hz > 0 && t + 1e-9 >= next_record) {
      next_record = t + 1.0 / opt.record_rate_hz;
      RunSample s;
      s.t = t;
      s.pos_W = st.base_pos_W;
      s.quat = st.base_quat;
      s.rotation = rotation;
      s.q = st.q;
      s.qd = st.qd;
      s.tau = st.tau;
      s.q_des = cmd.q_des;
      s.contact = st.foot_contact;
      s.stage = static_cast<int>(controller.stage());
      log->samples.push_back(s);
    }
    // Sequencing.
    const LoopStage stage = controller.stage();
    if (stage == LoopStage::kFault) {
      stop_reason = "controller fault: " + controller.fault() + " (in " + controller.detail() + " at " +
                    std::to_string(plan_start >= 0 ? t - plan_start : t) + " s)";
      m.fault = controller.fault();
      break;
    }
    if (!requested && t >= opt.stand_time) {
      if (ready_wait_start < 0) ready_wait_start = t;
      // A refusal while the controller is still settling is retried until max_ready_wait.
      if (controller.readyToJump() && controller.requestJump(task, &why)) {
        requested = true;
        request_time = t;
      } else if (t - ready_wait_start > opt.max_ready_wait) {
        stop_reason = why.empty() ? "controller never ready to jump" : "jump refused: " + why;
        break;
      }
    }
    if (requested && !landed) {
      if (stage == LoopStage::kLanded || stage == LoopStage::kStanding) {
        if (t - request_time > 0.05) {
          landed = true;
          landed_time = t;
        }
      } else if (t - request_time > opt.max_jump_time) {
        stop_reason = "controller did not finish the jump within " + std::to_string(opt.max_jump_time) + " s";
        break;
      }
    }
    if (landed && t - landed_time >= opt.settle_time) break;
  }
  const auto wall1 = std::chrono::steady_clock::now();
  m.wall_time = std::chrono::duration<double>(wall1 - wall0).count();
  m.sim_time = plant.time();
  m.realtime_factor = m.wall_time > 0 ? m.sim_time / m.wall_time : 0;
  if (log) log->plan_start_time = controller.planStartTime();
  if (opt.plan) {
    m.planned_takeoff_time = opt.plan->info.takeoff_time;
    m.planned_touchdown_time = opt.plan->info.touchdown_time;
    const TrajectoryFrame a = opt.plan->sample(opt.plan->info.takeoff_time);
    m.planned_takeoff_vel_W = a.body_vel_W;
    m.planned_takeoff_pos_W = a.body_pos_W;
    m.planned_touchdown_pos_W = opt.plan->sample(opt.plan->info.touchdown_time).body_pos_W;
    m.planned_takeoff_rate = a.body_omega_W[axis];
    m.planned_touchdown_rotation = opt.plan->sample(opt.plan->info.touchdown_time).body_rpy[axis == 2 ? 2 : axis];
  }

  // Final measurement.
  m.rotation = rotation;
  m.final_pos_W = st.base_pos_W;
  m.target_pos_W = task.targetPosition(robot);
  m.landing_position_error_m = std::hypot(st.base_pos_W.x() - m.target_pos_W.x(), st.base_pos_W.y() - m.target_pos_W.y());
  const Mat3 R_target = rotationFromRpy(task.targetRpy());
  const double geodesic = Eigen::AngleAxisd(R_target.transpose() * st.base_quat.toRotationMatrix()).angle();
  const double target_rotation = task.targetRpy()[axis];
  const double unwrapped = std::abs(rotation - target_rotation);
  m.landing_orientation_error_rad = unwrapped > M_PI ? unwrapped : geodesic;
  const Vec3 up = st.base_quat * Vec3::UnitZ();
  int feet_down = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) feet_down += st.foot_contact[leg] ? 1 : 0;
  const double stand_z = robot.standHeight() + task.landing_height + plant.landingSurfaceOffset();
  m.stood_after = landed && controller.stage() != LoopStage::kFault && feet_down == kNumLegs &&
                  up.z() > std::cos(0.2) && std::abs(st.base_pos_W.z() - stand_z) < 0.06 &&
                  st.base_vel_W.norm() < 0.15;
  std::ostringstream why_not;
  if (!stop_reason.empty()) why_not << stop_reason << "; ";
  if (!m.jumped) why_not << "never left the ground; ";
  if (m.landing_position_error_m > opt.position_tolerance)
    why_not << "landed " << m.landing_position_error_m << " m from the target; ";
  if (m.landing_orientation_error_rad > opt.orientation_tolerance)
    why_not << "orientation off by " << m.landing_orientation_error_rad << " rad (rotation " << rotation << " of "
            << target_rotation << "); ";
  if (m.non_foot_contacts > 0) {
    why_not << "non-foot contacts:";
    for (const auto& g : m.non_foot_contact_geoms) why_not << " " << g;
    why_not << "; ";
  }
  if (!m.stood_after) why_not << "not standing after (feet down " << feet_down << ", up.z " << up.z() << ", z "
                              << st.base_pos_W.z() << " vs " << stand_z << "); ";
  m.failure = why_not.str();
  if (m.failure.size() >= 2) m.failure.resize(m.failure.size() - 2);
  m.success = m.failure.empty();
  m.success_tight = m.success && m.landing_position_error_m <= opt.tight_position_tolerance &&
                    m.landing_orientation_error_rad <= opt.tight_orientation_tolerance;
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
