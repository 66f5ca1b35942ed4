#include "jump_ctrl/lcm_messages.h"

#include <chrono>
#include <cmath>

#include "jump_ctrl/online_planning.h"

namespace jump::fsm {
namespace {
constexpr double kOffAxis = 1e-9;
}

int64_t wallMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

int familyNumber(const std::string& name) {
  const auto f = familyFromName(name);
  return f ? static_cast<int>(*f) : -1;
}

bool taskFromCommand(const jump_command_lcmt& m, JumpTask* t, std::string* why) {
  *t = JumpTask();
  t->family = static_cast<JumpFamily>(m.family);
  const bool known = m.family >= 0 && m.family < kNumFamilies;
  const Vec3 p(m.target_position[0], m.target_position[1], m.target_position[2]);
  const Vec3 r(m.target_rpy[0], m.target_rpy[1], m.target_rpy[2]);
  // Non-finite values pass through: the controller refuses them with its own reason.
  if (known) {
    int dist_axis = 0, rot_axis = 1;  // sagittal: distance along x, rotation about y
    if (t->family == JumpFamily::kYawSpin) {
      dist_axis = -1;
      rot_axis = 2;
    } else if (isFrontal(t->family)) {
      dist_axis = 1;
      rot_axis = 0;
    }
    for (int i = 0; i < 2; ++i)
      if (i != dist_axis && std::abs(p[i]) > kOffAxis) return *why = "target position off the family's axis", false;
    for (int i = 0; i < 3; ++i)
      if (i != rot_axis && std::abs(r[i]) > kOffAxis) return *why = "target rotation off the family's axis", false;
    t->distance = dist_axis >= 0 ? p[dist_axis] : 0.0;
    t->rotation = r[rot_axis];
  }
  t->landing_height = p.z();
  t->landing_surface_start = m.landing_surface_start;
  if (m.num_obstacles < 0 || m.num_obstacles > kMaxObstacles)
    return *why = "num_obstacles must be in [0, " + std::to_string(kMaxObstacles) + "]", false;
  t->num_obstacles = m.num_obstacles;
  for (int i = 0; i < m.num_obstacles; ++i) {
    if (m.obstacle_kind[i] != 0 && m.obstacle_kind[i] != 1) return *why = "obstacle kind must be 0 (ground) or 1 (aerial)", false;
    Obstacle& o = t->obstacles[i];
    o.kind = m.obstacle_kind[i] == 0 ? Obstacle::Kind::kGround : Obstacle::Kind::kAerial;
    o.start = m.obstacle_start[i];
    o.end = m.obstacle_end[i];
    o.height = m.obstacle_height[i];
  }
  return true;
}

jump_command_lcmt commandFromTask(const JumpTask& t, int32_t sequence, int64_t timestamp_us) {
  jump_command_lcmt m{};  // mac all zero: unsigned until auth::sign
  m.timestamp_us = timestamp_us;
  m.sequence = sequence;
  m.family = static_cast<int32_t>(t.family);
  for (int i = 0; i < 3; ++i) m.target_position[i] = m.target_rpy[i] = 0.0;
  if (t.family == JumpFamily::kYawSpin) {
    m.target_rpy[2] = t.rotation;
  } else if (isFrontal(t.family)) {
    m.target_position[1] = t.distance;
    m.target_rpy[0] = t.rotation;
  } else {
    m.target_position[0] = t.distance;
    m.target_rpy[1] = t.rotation;
  }
  m.target_position[2] = t.landing_height;
  m.landing_surface_start = t.landing_surface_start;
  m.num_obstacles = t.num_obstacles;
  for (int i = 0; i < kMaxObstacles; ++i) {
    m.obstacle_kind[i] = t.obstacles[i].kind == Obstacle::Kind::kGround ? 0 : 1;
    m.obstacle_start[i] = t.obstacles[i].start;
    m.obstacle_end[i] = t.obstacles[i].end;
    m.obstacle_height[i] = t.obstacles[i].height;
  }
  return m;
}

jump_status_lcmt statusMessage(const JumpStatus& s, const ProcessStatus& p, int64_t timestamp_us) {
  jump_status_lcmt m;
  m.timestamp_us = timestamp_us;
  m.robot_time = s.time;
  m.ticks = static_cast<int64_t>(s.ticks);
  m.control_mode = static_cast<int32_t>(s.control_mode);
  m.fsm_state = static_cast<int32_t>(s.state);
  m.fsm_state_name = fsmStateName(s.state);
  m.operating_mode = static_cast<int32_t>(s.operating_mode);
  m.jump_stage = static_cast<int32_t>(s.stage);
  m.jump_stage_name = jumpStageName(s.stage);
  m.stage_time = s.stage_time;
  m.accepted_sequence = static_cast<int32_t>(s.accepted_sequence);
  m.last_sequence_seen = static_cast<int32_t>(s.last_sequence_seen);
  m.refused_sequence = static_cast<int32_t>(s.refused_sequence);
  m.last_refusal = s.last_refusal;
  m.fsm_command_sequence = p.fsm_command_sequence;
  m.fsm_command_response = p.fsm_command_response;
  m.fault = s.fault;
  m.selected_entry = s.selected_entry;
  m.selection_distance = s.selection_distance;
  m.touchdown_detected = s.touchdown_detected;
  m.touchdown_time = s.touchdown_time;
  m.planned_touchdown_time = s.planned_touchdown_time;
  m.jumps_completed = static_cast<int32_t>(s.jumps_completed);
  m.requests_accepted = static_cast<int32_t>(s.requests_accepted);
  m.requests_refused = static_cast<int32_t>(s.requests_refused);
  m.commands_received = p.commands_received;
  m.standing = s.standing;
  m.loop_overruns = p.loop_overruns;
  m.command_auth = p.command_auth;
  m.auth_refused = p.auth_refused;
  m.auth_refusal = p.auth_refusal;
  m.armed = p.armed;
  m.arm_remaining = p.arm_remaining;
  m.disarm_reason = p.disarm_reason;
  m.stop_latched = s.stop_latched;
  m.loop_ticks_timed = p.loop_ticks_timed;
  m.loop_lateness_p50 = p.loop_lateness_p50;
  m.loop_lateness_p99 = p.loop_lateness_p99;
  m.loop_lateness_max = p.loop_lateness_max;
  m.online_planning = p.online_planning;
  m.online_state = p.online_state;
  m.online_state_name = onlineStateName(static_cast<OnlineState>(p.online_state));
  m.online_sequence = p.online_sequence;
  m.online_evaluations = p.online_evaluations;
  m.online_feasible = p.online_feasible;
  m.online_best_fitness = p.online_best_fitness;
  m.online_seconds = p.online_seconds;
  m.online_message = p.online_message;
  return m;
}

leg_control_data_lcmt legDataMessage(const ControllerData& d) {
  leg_control_data_lcmt m;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegControllerData& l = d.legData[leg];
    for (int j = 0; j < 3; ++j) {
      const int i = jointIndex(leg, j);
      m.q[i] = static_cast<float>(l.q[j]);
      m.qd[i] = static_cast<float>(l.qd[j]);
      m.p[i] = static_cast<float>(l.p[j]);
      m.v[i] = static_cast<float>(l.v[j]);
      m.tau_est[i] = static_cast<float>(l.tauEstimate[j]);
    }
  }
  return m;
}

leg_control_command_lcmt legCommandMessage(const ControllerData& d) {
  leg_control_command_lcmt m;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegControllerCommand& c = d.legCommand[leg];
    for (int j = 0; j < 3; ++j) {
      const int i = jointIndex(leg, j);
      // Joint targets as sent to the back end (after the safety clamps); Cartesian terms as the state asked.
      m.tau_ff[i] = static_cast<float>(d.jointCommands.tau_ff[i]);
      m.f_ff[i] = static_cast<float>(c.forceFeedForward[j]);
      m.q_des[i] = static_cast<float>(d.jointCommands.q_des[i]);
      m.qd_des[i] = static_cast<float>(d.jointCommands.qd_des[i]);
      m.p_des[i] = static_cast<float>(c.pDes[j]);
      m.v_des[i] = static_cast<float>(c.vDes[j]);
      m.kp_cartesian[i] = static_cast<float>(c.kpCartesian(j, j));
      m.kd_cartesian[i] = static_cast<float>(c.kdCartesian(j, j));
      m.kp_joint[i] = static_cast<float>(d.jointCommands.kp[i]);
      m.kd_joint[i] = static_cast<float>(d.jointCommands.kd[i]);
    }
  }
  return m;
}

state_estimator_lcmt stateEstimateMessage(const ControllerData& d) {
  const StateEstimate& e = d.stateEstimate;
  state_estimator_lcmt m;
  for (int i = 0; i < 3; ++i) {
    m.p[i] = static_cast<float>(e.position[i]);
    m.vWorld[i] = static_cast<float>(e.vWorld[i]);
    m.vBody[i] = static_cast<float>(e.vBody[i]);
    m.rpy[i] = static_cast<float>(e.rpy[i]);
    m.omegaBody[i] = static_cast<float>(e.omegaBody[i]);
    m.omegaWorld[i] = static_cast<float>(e.omegaWorld[i]);
  }
  m.quat[0] = static_cast<float>(e.orientation.w());
  m.quat[1] = static_cast<float>(e.orientation.x());
  m.quat[2] = static_cast<float>(e.orientation.y());
  m.quat[3] = static_cast<float>(e.orientation.z());
  return m;
}

}  // namespace jump::fsm
