#include "jump_sim/mujoco_plant.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <mutex>

#include "jump/leg_kinematics.h"
#include "jump_sim/mjcf_builder.h"

namespace jump::sim {
namespace {

// MuJoCo's default error handler exits the process. Ours records the message; the plant checks it after
// every call into MuJoCo and marks itself failed. The warning handler keeps the last message for the plant to
// collect (MuJoCo's default prints it and writes MUJOCO_LOG.TXT).
thread_local std::string t_mujoco_error;
thread_local std::string t_mujoco_warning;
void onMujocoError(const char* msg) { t_mujoco_error = msg ? msg : "unknown MuJoCo error"; }
void onMujocoWarning(const char* msg) { t_mujoco_warning = msg ? msg : "unknown MuJoCo warning"; }

static_assert(mjNWARNING == 8, "MujocoPlant::warning_seen_ holds one count per MuJoCo warning kind");
constexpr const char* kWarningNames[mjNWARNING] = {
    "near-singular inertia matrix", "contact buffer full",   "constraint buffer full", "visual scene full",
    "bad number in qpos",           "bad number in qvel",    "bad number in qacc",     "bad number in ctrl"};

// Process-wide record of the warnings (mujocoWarningTotal, mujocoWarningTexts).
std::atomic<long> g_warning_total{0};
std::mutex g_warning_mutex;
std::vector<std::string> g_warning_texts;
void installHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = onMujocoError;
    mju_user_warning = onMujocoWarning;
  });
}

// *warning: the compiler's warning for a model it accepted ("" when none).
mjModel* loadFromMemory(const std::string& xml, std::string* warning) {
  installHandlers();
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* kName = "mini_cheetah.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(xml.size())) != 0)
    throw ConfigError("MuJoCo VFS: cannot create the model file");
  const int idx = mj_findFileVFS(vfs.get(), kName);
  std::memcpy(vfs->filedata[idx], xml.data(), xml.size());
  char err[1024] = {0};
  t_mujoco_error.clear();
  t_mujoco_warning.clear();
  mjModel* m = mj_loadXML(kName, vfs.get(), err, sizeof(err));
  mj_deleteVFS(vfs.get());
  if (!m) throw ConfigError(std::string("MuJoCo refused the generated MJCF: ") + err + " " + t_mujoco_error);
  *warning = err;
  if (!t_mujoco_warning.empty()) *warning += (warning->empty() ? "" : "; ") + t_mujoco_warning;
  t_mujoco_warning.clear();
  return m;
}

int requireId(const mjModel* m, int type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw ConfigError("MuJoCo model has no object named " + name);
  return id;
}

// Which sides of a contact belong to the robot (the bodies under the trunk's free joint): world-world contacts
// are none of ours, robot-robot ones are self contacts (SimConfig::self_collision).
struct ContactSides {
  bool robot1, robot2;
  bool ours() const { return robot1 || robot2; }
  bool self() const { return robot1 && robot2; }
};
ContactSides contactSides(const mjModel* m, const mjContact& con, int trunk_body) {
  return {m->body_rootid[m->geom_bodyid[con.geom1]] == trunk_body, m->body_rootid[m->geom_bodyid[con.geom2]] == trunk_body};
}
}  // namespace

long mujocoWarningTotal() { return g_warning_total.load(); }

std::vector<std::string> mujocoWarningTexts() {
  std::lock_guard<std::mutex> lock(g_warning_mutex);
  return g_warning_texts;
}

MujocoPlant::MujocoPlant(const RobotModel& robot, const SimConfig& config, const JumpTask* task)
    : robot_(robot), config_(config), mjcf_(buildMjcf(robot, config, task)) {
  std::string compile_warning;
  model_ = loadFromMemory(mjcf_, &compile_warning);
  if (!compile_warning.empty()) recordWarning("model compiler", compile_warning, 1);
  data_ = mj_makeData(model_);
  if (!data_) {
    mj_deleteModel(model_);
    throw ConfigError("MuJoCo: cannot allocate mjData");
  }
  try {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      for (int j = 0; j < kJointsPerLeg; ++j) {
        const int jid = requireId(model_, mjOBJ_JOINT, jointName(leg, j));
        qpos_adr_[jointIndex(leg, j)] = model_->jnt_qposadr[jid];
        dof_adr_[jointIndex(leg, j)] = model_->jnt_dofadr[jid];
        model_->dof_frictionloss[dof_adr_[jointIndex(leg, j)]] = config_.joint_dry_friction;
        const int aid = requireId(model_, mjOBJ_ACTUATOR, jointName(leg, j));
        if (aid != jointIndex(leg, j)) throw ConfigError("MuJoCo actuator order differs from the joint order");
      }
      foot_geom_[leg] = requireId(model_, mjOBJ_GEOM, footGeomName(leg));
    }
    trunk_body_ = requireId(model_, mjOBJ_BODY, kTrunkBody);
    ground_geom_ = requireId(model_, mjOBJ_GEOM, kGroundGeom);
    desk_geom_ = mj_name2id(model_, mjOBJ_GEOM, "desk");
    obstacle_geom_.assign(model_->ngeom, 0);
    for (int g = 0; g < model_->ngeom; ++g) {
      const char* n = mj_id2name(model_, mjOBJ_GEOM, g);
      obstacle_geom_[g] = n != nullptr && std::strncmp(n, "obstacle", 8) == 0;
    }
    const int sid = requireId(model_, mjOBJ_SENSOR, "imu_accel");
    accel_sensor_adr_ = model_->sensor_adr[sid];
  } catch (...) {
    mj_deleteData(data_);
    mj_deleteModel(model_);
    throw;
  }
  torque_scale_.fill(1.0);
  for (Vec3& o : stance_offsets_B_) o.setZero();
  resetToStand();
}

MujocoPlant::~MujocoPlant() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void MujocoPlant::resetToStand() {
  mj_resetData(model_, data_);
  warning_seen_.fill(0);  // mj_resetData zeroes mjData's warning counts; warnings_ keeps what was recorded
  // The ground moved in the previous run's flight goes back under the take-off.
  if (desk_geom_ < 0) {
    model_->geom_pos[3 * ground_geom_ + 2] -= landing_offset_applied_;
    landing_offset_applied_ = 0;
  }
  feet_were_down_ = false;
  JointVector q = robot_.standJointVector();
  const LegKinematics kin(robot_);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (stance_offsets_B_[leg].isZero()) continue;
    const Vec3 q_leg = legJoints(q, leg);
    Vec3 q_new;
    if (!kin.inverse(leg, kin.footInBody(leg, q_leg) + stance_offsets_B_[leg], &q_new))
      throw ConfigError("stance offset puts the " + std::string(legName(leg)) + " foot out of reach");
    for (int j = 0; j < kJointsPerLeg; ++j) q[jointIndex(leg, j)] = q_new[j];
  }
  setState(Vec3(0, 0, robot_.standHeight() + config_.ground_clearance), Quat::Identity(), q, Vec3::Zero(),
           Vec3::Zero(), JointVector{});
  failed_ = false;
  error_.clear();
}

void MujocoPlant::setState(const Vec3& p, const Quat& quat, const JointVector& q, const Vec3& v_W,
                           const Vec3& omega_B, const JointVector& qd) {
  const Quat qn = quat.normalized();
  for (int i = 0; i < 3; ++i) data_->qpos[i] = p[i];
  data_->qpos[3] = qn.w();
  data_->qpos[4] = qn.x();
  data_->qpos[5] = qn.y();
  data_->qpos[6] = qn.z();
  for (int i = 0; i < 3; ++i) {
    data_->qvel[i] = v_W[i];
    data_->qvel[3 + i] = omega_B[i];
  }
  for (int i = 0; i < kNumJoints; ++i) {
    data_->qpos[qpos_adr_[i]] = q[i];
    data_->qvel[dof_adr_[i]] = qd[i];
  }
  for (int i = 0; i < model_->nu; ++i) data_->ctrl[i] = 0;
  last_tau_ = JointVector{};
  touching_count_ = 0;
  onset_count_ = 0;
  t_mujoco_error.clear();
  t_mujoco_warning.clear();
  mj_forward(model_, data_);
  checkAfterStep();
}

void MujocoPlant::torqueRange(JointVector* lo, JointVector* hi) const {
  for (int i = 0; i < kNumJoints; ++i) {
    const int j = i % 3;
    const double tau_max = robot_.tau_max[j];
    (*lo)[i] = -tau_max;
    (*hi)[i] = tau_max;
    if (!config_.torque_speed_limit) continue;
    // Cheetah-Software ActuatorModel: back-EMF 2 kt (gear qd) eats into the battery voltage.
    const double gear = robot_.gear_ratio[j], kt = config_.motor_kt, R = config_.motor_resistance;
    const double V = config_.battery_voltage;
    const double bemf = 2.0 * kt * gear * data_->qvel[dof_adr_[i]];
    const double per_volt = gear * 1.5 * kt / R;  // joint Nm per volt across the winding
    (*lo)[i] = std::clamp(per_volt * (-V - bemf), -tau_max, tau_max);
    (*hi)[i] = std::clamp(per_volt * (V - bemf), -tau_max, tau_max);
  }
}

bool MujocoPlant::step(const JointVector& tau) {
  if (failed_) return false;
  JointVector lo, hi;
  torqueRange(&lo, &hi);
  for (int i = 0; i < kNumJoints; ++i) {
    const double t = std::isfinite(tau[i]) ? std::clamp(tau[i], lo[i], hi[i]) : 0.0;
    last_tau_[i] = t * torque_scale_[i];
    data_->ctrl[i] = last_tau_[i];
  }
  t_mujoco_error.clear();
  t_mujoco_warning.clear();
  const double t0 = data_->time;
  mj_step(model_, data_);
  const bool ok = checkAfterStep();
  // mj_step's collision pass ran on the state at t0: data_->contact is that state's contact set.
  latchContacts(t0);
  if (ok && landing_offset_ != landing_offset_applied_) shiftLandingSurfaceInFlight();
  return ok;
}

void MujocoPlant::latchContacts(double t0) {
  std::array<int, kMaxTouching> now{};
  int n = 0;
  bool any_robot_world = false;
  int feet_down = 0;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& con = data_->contact[i];
    const ContactSides sides = contactSides(model_, con, trunk_body_);
    if (!sides.ours()) continue;
    const int rg = sides.robot1 ? con.geom1 : con.geom2, og = sides.robot1 ? con.geom2 : con.geom1;
    bool foot = false;
    for (int l = 0; l < kNumLegs; ++l) foot = foot || foot_geom_[l] == rg;
    if (!sides.self()) any_robot_world = true;
    if (foot && !sides.self()) ++feet_down;
    const bool forbidden = sides.self() || !foot || obstacle_geom_[og];
    if (!forbidden) continue;
    const int code = rg * model_->ngeom + og;
    bool dup = false;
    for (int k = 0; k < n; ++k) dup = dup || now[k] == code;
    if (dup || n == kMaxTouching) continue;
    now[n++] = code;
    bool was = false;
    for (int k = 0; k < touching_count_; ++k) was = was || touching_[k] == code;
    if (was) continue;
    if (onset_count_ < kMaxContactOnsets) onsets_[onset_count_] = ContactOnset{t0, rg, og};
    ++onset_count_;
  }
  touching_ = now;
  touching_count_ = n;
  if (feet_down == kNumLegs) feet_were_down_ = true;
  robot_touches_world_ = any_robot_world;
}

void MujocoPlant::shiftLandingSurfaceInFlight() {
  if (desk_geom_ >= 0 || !feet_were_down_ || robot_touches_world_) return;
  model_->geom_pos[3 * ground_geom_ + 2] += landing_offset_ - landing_offset_applied_;
  landing_offset_applied_ = landing_offset_;
}

std::string MujocoPlant::contactOnsetName(const ContactOnset& o) const {
  const char* rn = mj_id2name(model_, mjOBJ_GEOM, o.robot_geom);
  const char* on = mj_id2name(model_, mjOBJ_GEOM, o.other_geom);
  return std::string(rn ? rn : "?") + "/" + (on ? on : "?");
}

void MujocoPlant::setFriction(double mu) {
  for (int g = 0; g < model_->ngeom; ++g) model_->geom_friction[3 * g] = mu;
}

void MujocoPlant::scaleTrunkMass(double factor) {
  model_->body_mass[trunk_body_] *= factor;
  for (int i = 0; i < 3; ++i) model_->body_inertia[3 * trunk_body_ + i] *= factor;
  refreshConstants();
}

void MujocoPlant::offsetTrunkCom(const Vec3& offset_B) {
  for (int i = 0; i < 3; ++i) model_->body_ipos[3 * trunk_body_ + i] += offset_B[i];
  refreshConstants();
}

void MujocoPlant::refreshConstants() {
  // Derived constants (subtree masses, inverse weights used by the constraint solver) follow the new masses.
  mj_setConst(model_, data_);
  resetToStand();
}

void MujocoPlant::setTorqueScale(const JointVector& s) { torque_scale_ = s; }

void MujocoPlant::setLandingSurfaceOffset(double dz) {
  landing_offset_ = dz;
  if (desk_geom_ < 0) return;
  model_->geom_pos[3 * desk_geom_ + 2] += dz - landing_offset_applied_;
  landing_offset_applied_ = dz;
  mj_forward(model_, data_);
}

void MujocoPlant::setStanceOffsets(const std::array<Vec3, kNumLegs>& offsets_B) {
  stance_offsets_B_ = offsets_B;
  for (auto& o : stance_offsets_B_) o.z() = 0;
}

JointVector MujocoPlant::pdTorque(const JointCommands& c) const {
  JointVector lo, hi;
  torqueRange(&lo, &hi);
  JointVector tau{};
  for (int i = 0; i < kNumJoints; ++i) {
    const double q = data_->qpos[qpos_adr_[i]], qd = data_->qvel[dof_adr_[i]];
    const double t = c.tau_ff[i] + c.kp[i] * (c.q_des[i] - q) + c.kd[i] * (c.qd_des[i] - qd);
    tau[i] = std::isfinite(t) ? std::clamp(t, lo[i], hi[i]) : 0.0;
  }
  return tau;
}

bool MujocoPlant::stepPd(const JointCommands& commands) { return step(pdTorque(commands)); }

void MujocoPlant::recordWarning(const std::string& what, const std::string& detail, long occurrences) {
  warning_count_ += occurrences;
  g_warning_total += occurrences;
  const std::string line = what + " (" + detail + ")";
  bool listed = false;
  for (const std::string& w : warnings_) listed = listed || w.compare(0, what.size() + 2, what + " (") == 0;
  if (!listed && warnings_.size() < static_cast<size_t>(kMaxWarningTexts)) warnings_.push_back(line);
  std::lock_guard<std::mutex> lock(g_warning_mutex);
  if (g_warning_texts.size() < static_cast<size_t>(kMaxWarningTexts) &&
      std::find(g_warning_texts.begin(), g_warning_texts.end(), line) == g_warning_texts.end())
    g_warning_texts.push_back(line);
}

void MujocoPlant::collectWarnings() {
  bool counted = false;
  for (int k = 0; k < mjNWARNING; ++k) {
    const int n = data_->warning[k].number;
    // MuJoCo resets mjData itself on a bad qacc (the counts restart): a count below the recorded one is new.
    const int fresh = n >= warning_seen_[k] ? n - warning_seen_[k] : n;
    warning_seen_[k] = n;
    if (fresh <= 0) continue;
    counted = true;
    recordWarning(kWarningNames[k], mju_warningText(k, data_->warning[k].lastinfo), fresh);
  }
  // A warning MuJoCo raised outside mjData's counters (the handler's message alone).
  if (!t_mujoco_warning.empty() && !counted) recordWarning("MuJoCo warning", t_mujoco_warning, 1);
  t_mujoco_warning.clear();
}

bool MujocoPlant::checkAfterStep() {
  collectWarnings();
  if (!t_mujoco_error.empty()) {
    failed_ = true;
    error_ = "MuJoCo error: " + t_mujoco_error;
    return false;
  }
  if (data_->warning[mjWARN_BADQACC].number > 0 || data_->warning[mjWARN_BADQPOS].number > 0 ||
      data_->warning[mjWARN_BADQVEL].number > 0) {
    failed_ = true;
    error_ = "MuJoCo: simulation diverged (bad qacc/qpos/qvel)";
    return false;
  }
  if (data_->warning[mjWARN_CONTACTFULL].number > 0 || data_->warning[mjWARN_CNSTRFULL].number > 0) {
    failed_ = true;
    error_ = "MuJoCo: contact/constraint buffer full";
    return false;
  }
  for (int i = 0; i < model_->nq; ++i)
    if (!std::isfinite(data_->qpos[i])) {
      failed_ = true;
      error_ = "MuJoCo: non-finite state";
      return false;
    }
  return true;
}

double MujocoPlant::time() const { return data_->time; }
double MujocoPlant::timestep() const { return model_->opt.timestep; }

PlantState MujocoPlant::state() const {
  PlantState s;
  state(&s);
  return s;
}

void MujocoPlant::state(PlantState* s) const {
  s->time = data_->time;
  s->base_pos_W = Vec3(data_->qpos[0], data_->qpos[1], data_->qpos[2]);
  s->base_quat = Quat(data_->qpos[3], data_->qpos[4], data_->qpos[5], data_->qpos[6]).normalized();
  s->base_vel_W = Vec3(data_->qvel[0], data_->qvel[1], data_->qvel[2]);
  s->omega_B = Vec3(data_->qvel[3], data_->qvel[4], data_->qvel[5]);
  s->accel_B = Vec3(data_->sensordata[accel_sensor_adr_], data_->sensordata[accel_sensor_adr_ + 1],
                    data_->sensordata[accel_sensor_adr_ + 2]);
  for (int i = 0; i < kNumJoints; ++i) {
    s->q[i] = data_->qpos[qpos_adr_[i]];
    s->qd[i] = data_->qvel[dof_adr_[i]];
    s->tau[i] = last_tau_[i];
  }
  mj_subtreeVel(model_, data_);
  for (int i = 0; i < 3; ++i) {
    s->com_W[i] = data_->subtree_com[3 * trunk_body_ + i];
    s->com_vel_W[i] = data_->subtree_linvel[3 * trunk_body_ + i];
    s->angular_momentum_W[i] = data_->subtree_angmom[3 * trunk_body_ + i];
  }
  s->foot_contact.fill(false);
  for (auto& f : s->foot_force_W) f.setZero();
  s->non_foot_contact_count = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int g = foot_geom_[leg];
    s->foot_pos_W[leg] = Vec3(data_->geom_xpos[3 * g], data_->geom_xpos[3 * g + 1], data_->geom_xpos[3 * g + 2]);
    mjtNum v6[6];
    mj_objectVelocity(model_, data_, mjOBJ_GEOM, g, v6, 0);  // [angular; linear] at the centre, world
    const Vec3 w(v6[0], v6[1], v6[2]), v(v6[3], v6[4], v6[5]);
    const Vec3 v_bottom = v + w.cross(Vec3(0, 0, -model_->geom_size[3 * g]));
    s->foot_slip_speed[leg] = std::hypot(v_bottom.x(), v_bottom.y());
  }
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& con = data_->contact[i];
    const ContactSides sides = contactSides(model_, con, trunk_body_);
    if (!sides.ours()) continue;
    if (sides.self()) {
      ++s->non_foot_contact_count;
      continue;
    }
    const bool r2 = sides.robot2;
    const int robot_geom = sides.robot1 ? con.geom1 : con.geom2;
    int leg = -1;
    for (int l = 0; l < kNumLegs; ++l)
      if (foot_geom_[l] == robot_geom) leg = l;
    if (leg < 0) {
      ++s->non_foot_contact_count;
      continue;
    }
    mjtNum f6[6];
    mj_contactForce(model_, data_, i, f6);
    // f6 is in the contact frame (normal first), force of geom1 on geom2... as the contact frame rows.
    Vec3 f_c(f6[0], f6[1], f6[2]);
    Mat3 frame;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) frame(r, c) = con.frame[3 * r + c];
    Vec3 f_W = frame.transpose() * f_c;  // force on geom2 from geom1 (contact normal points 1 -> 2)
    if (!r2) f_W = -f_W;                  // we want the force of the world on the robot geom
    s->foot_contact[leg] = true;
    s->foot_force_W[leg] += f_W;
  }
}

std::vector<ContactPoint> MujocoPlant::contacts() const {
  std::vector<ContactPoint> out;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& con = data_->contact[i];
    const ContactSides sides = contactSides(model_, con, trunk_body_);
    if (!sides.ours()) continue;
    // A self contact lists the other robot geom as its "world" geom and is never a foot contact.
    const bool self = sides.self(), r2 = sides.robot2;
    const int rg = sides.robot1 ? con.geom1 : con.geom2, wg = sides.robot1 ? con.geom2 : con.geom1;
    ContactPoint p;
    const char* rn = mj_id2name(model_, mjOBJ_GEOM, rg);
    const char* wn = mj_id2name(model_, mjOBJ_GEOM, wg);
    p.robot_geom = rn ? rn : "?";
    p.world_geom = wn ? wn : "?";
    for (int l = 0; l < kNumLegs; ++l) {
      if (foot_geom_[l] == rg && !self) p.is_foot = true;
      if (p.robot_geom.rfind(legName(l), 0) == 0) p.leg = l;
    }
    p.position_W = Vec3(con.pos[0], con.pos[1], con.pos[2]);
    mjtNum f6[6];
    mj_contactForce(model_, data_, i, f6);
    Mat3 frame;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) frame(r, c) = con.frame[3 * r + c];
    Vec3 f_W = frame.transpose() * Vec3(f6[0], f6[1], f6[2]);
    if (!r2 || self) f_W = -f_W;  // on the robot geom (geom1 of a self contact)
    p.force_W = f_W;
    out.push_back(p);
  }
  return out;
}

}  // namespace jump::sim
