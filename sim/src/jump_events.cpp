#include "jump_sim/jump_events.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace jump::sim {

int rotationAxis(JumpFamily family) {
  if (family == JumpFamily::kYawSpin) return 2;
  return isFrontal(family) ? 0 : 1;
}

int feetDown(const PlantState& st) {
  int feet_down = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) feet_down += st.foot_contact[leg] ? 1 : 0;
  return feet_down;
}

JumpEventDetector::JumpEventDetector(JumpFamily family, double dt) : axis_(rotationAxis(family)), dt_(dt) {}

void JumpEventDetector::observe(const MujocoPlant& plant, const PlantState& st, double plan_start,
                                JumpMetrics* m) {
  // Continuous rotation about the family's axis from the world angular velocity.
  const Vec3 omega_W = st.base_quat * st.omega_B;
  const double rate = omega_W[axis_];
  rotation_ += rate * dt_;
  for (int i = 0; i < kNumJoints; ++i) m->peak_torque_nm = std::max(m->peak_torque_nm, std::abs(st.tau[i]));
  // Forbidden contacts, latched by the plant at every physics step (a touch between two ticks counts).
  readContactOnsets(plant, m);
  const int feet_down = feetDown(st);
  if (plan_start >= 0 && !airborne_) observePush(st, plan_start, rate, feet_down, m);
  if (airborne_ && !touched_) observeFlight(st, plan_start, rate, feet_down, m);
}

// Counts the plant's forbidden-contact onsets since the last call (non-foot geom on anything, self contact, foot on
// an obstacle; the plan keeps its feet 3 cm clear of every obstacle, the ground and the desk are fine) and names
// each new pair once.
void JumpEventDetector::readContactOnsets(const MujocoPlant& plant, JumpMetrics* m) {
  const int count = plant.contactOnsetCount();
  for (int i = seen_onsets_; i < count; ++i) {
    ++m->non_foot_contacts;
    if (i >= MujocoPlant::kMaxContactOnsets) continue;
    const std::string name = plant.contactOnsetName(plant.contactOnset(i));
    bool listed = false;
    for (const auto& g : m->non_foot_contact_geoms) listed = listed || g == name;
    if (!listed) m->non_foot_contact_geoms.push_back(name);
  }
  seen_onsets_ = count;
}

void JumpEventDetector::observePush(const PlantState& st, double plan_start, double rate, int feet_down,
                                    JumpMetrics* m) {
  // Slip: the foot's material point at the contact sliding over the ground (rolling is not slip).
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (st.foot_contact[leg]) {
      stance_slip_[leg] += st.foot_slip_speed[leg] * dt_;
      m->max_stance_slip_m = std::max(m->max_stance_slip_m, stance_slip_[leg]);
    }
  }
  if (feet_down > 0) {
    airborne_since_ = -1;
    return;
  }
  if (airborne_since_ < 0) {
    airborne_since_ = st.time;
    m->takeoff_com_vel_W = st.com_vel_W;
    m->takeoff_body_vel_W = st.base_vel_W;
    m->takeoff_pos_W = st.base_pos_W;
    m->takeoff_rate = rate;
    m->takeoff_angular_momentum = st.angular_momentum_W[axis_];
  }
  if (st.time - airborne_since_ > kTakeoffConfirmTime) {
    airborne_ = true;
    m->jumped = true;
    m->takeoff_time = airborne_since_ - plan_start;
  }
}

void JumpEventDetector::observeFlight(const PlantState& st, double plan_start, double rate, int feet_down,
                                      JumpMetrics* m) {
  m->flight_max_rate = std::max(m->flight_max_rate, std::abs(rate));
  // Touchdown: a foot, or any other robot geom, on the world.
  if (feet_down == 0 && st.non_foot_contact_count == 0) return;
  touched_ = true;
  m->touchdown_time = st.time - plan_start;
  m->touchdown_rotation = rotation_;
  m->touchdown_com_vel_W = st.com_vel_W;
  m->touchdown_pos_W = st.base_pos_W;
}

}  // namespace jump::sim
