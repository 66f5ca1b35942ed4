#include "jump_sim/cheetah_reference.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "jump/interpolation.h"
#include "jump/leg_kinematics.h"
#include "jump_sim/mujoco_plant.h"

namespace jump::sim {
namespace {

constexpr int kRowBytes = CheetahPlan::kColumns * 4;

// Little-endian IEEE-754 float32 at `p`, independent of the host's byte order.
double floatAt(const unsigned char* p) {
  const std::uint32_t bits = std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
                             std::uint32_t(p[3]) << 24;
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

CheetahPlanRow rowFromColumns(const double* c) {
  CheetahPlanRow r;
  r.x = c[0], r.z = c[1], r.pitch = c[2];
  r.q = {c[3], c[4], c[5], c[6]};
  r.x_rate = c[7], r.z_rate = c[8], r.pitch_rate = c[9];
  r.qd = {c[10], c[11], c[12], c[13]};
  r.tau_pair = {c[14], c[15], c[16], c[17]};
  r.force_front_x = c[18], r.force_front_z = c[19], r.force_rear_x = c[20], r.force_rear_z = c[21];
  return r;
}

// Why a row's values cannot be a plan's ("" when they can).
std::string implausible(const double* c) {
  static constexpr const char* kNames[CheetahPlan::kColumns] = {
      "x", "z", "pitch", "front hip", "front knee", "rear hip", "rear knee", "x rate", "z rate", "pitch rate",
      "front hip rate", "front knee rate", "rear hip rate", "rear knee rate", "front hip torque", "front knee torque",
      "rear hip torque", "rear knee torque", "front force x", "front force z", "rear force x", "rear force z"};
  std::ostringstream os;
  for (int i = 0; i < CheetahPlan::kColumns; ++i)
    if (!std::isfinite(c[i])) os << "column " << i << " (" << kNames[i] << ") is not finite";
  if (!os.str().empty()) return os.str();
  auto beyond = [&](int i, double limit, const char* unit) {
    if (std::abs(c[i]) > limit) os << "column " << i << " (" << kNames[i] << ") = " << c[i] << " " << unit
                                   << " is beyond +-" << limit;
  };
  for (int i : {0, 1}) beyond(i, 10.0, "m");
  beyond(2, 4 * M_PI, "rad");
  for (int i = 3; i < 7; ++i) beyond(i, 2 * M_PI, "rad");
  for (int i = 7; i < 14; ++i) beyond(i, 1000.0, "per s");
  for (int i = 14; i < 22; ++i) beyond(i, 10000.0, "Nm or N");
  return os.str();
}

SagittalJoints lerpJoints(const SagittalJoints& a, const SagittalJoints& b, double s) {
  return {lerp(a.front_hip, b.front_hip, s), lerp(a.front_knee, b.front_knee, s), lerp(a.rear_hip, b.rear_hip, s),
          lerp(a.rear_knee, b.rear_knee, s)};
}

SagittalJoints scaled(const SagittalJoints& j, double k) {
  return {k * j.front_hip, k * j.front_knee, k * j.rear_hip, k * j.rear_knee};
}

const CheetahPlanRow& rowAt(const CheetahPlan& plan, int row) {
  return plan.rows[std::clamp(row, 0, static_cast<int>(plan.rows.size()) - 1)];
}

// Ramp fraction of `row` through [start, end), clamped to [0, 1].
double rampFraction(int row, int start, int end) { return std::clamp(double(row - start) / (end - start), 0.0, 1.0); }

// The plan row played: its posture and rates, 1.2 x the pair torque halved per leg while playing, gains 10 / 1.
SagittalCommand playedRow(const CheetahPlan& plan, int row, bool playing) {
  constexpr double kTauMult = 1.2;
  const CheetahPlanRow& r = rowAt(plan, row);
  SagittalCommand c;
  c.q = r.q;
  c.qd = r.qd;
  c.tau = scaled(r.tau_pair, playing ? kTauMult / 2.0 : 0.0);
  c.kp = 10;
  c.kd = 1;
  return c;
}

}  // namespace

CheetahPlan parseCheetahPlan(const std::string& bytes, const std::string& what) {
  if (bytes.empty()) throw ConfigError("Cheetah-Software plan " + what + ": empty file, no rows");
  if (bytes.size() % kRowBytes != 0) {
    std::ostringstream os;
    os << "Cheetah-Software plan " << what << ": " << bytes.size() << " bytes are not whole rows of "
       << CheetahPlan::kColumns << " float32 (" << kRowBytes << " bytes each): " << bytes.size() / kRowBytes
       << " rows and " << bytes.size() % kRowBytes << " bytes left over (truncated or not a plan file)";
    throw ConfigError(os.str());
  }
  CheetahPlan plan;
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const size_t n = bytes.size() / kRowBytes;
  plan.rows.reserve(n);
  double c[CheetahPlan::kColumns];
  for (size_t r = 0; r < n; ++r) {
    for (int i = 0; i < CheetahPlan::kColumns; ++i) c[i] = floatAt(data + r * kRowBytes + 4 * i);
    const std::string why = implausible(c);
    if (!why.empty())
      throw ConfigError("Cheetah-Software plan " + what + ": row " + std::to_string(r) + ": " + why +
                        " (corrupt, or not a 22-column plan)");
    plan.rows.push_back(rowFromColumns(c));
  }
  return plan;
}

CheetahPlan readCheetahPlan(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("cannot open Cheetah-Software plan " + path);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw ConfigError("cannot read Cheetah-Software plan " + path);
  return parseCheetahPlan(bytes, path);
}

const char* cheetahMotionName(CheetahMotion m) { return m == CheetahMotion::kBackFlip ? "back_flip" : "front_jump"; }

bool cheetahMotionFromName(const std::string& name, CheetahMotion* m) {
  if (name == "back_flip") return *m = CheetahMotion::kBackFlip, true;
  if (name == "front_jump") return *m = CheetahMotion::kFrontJump, true;
  return false;
}

SagittalCommand backFlipCommand(const CheetahPlan& plan, int row, bool playing) {
  constexpr int kLandingStart = 600, kLandingEnd = 650;  // tuck_iteration, ramp_end_iteration
  const SagittalJoints kLanding{-0.8425, 1.70, -1.0525, 1.65};
  SagittalCommand c = playedRow(plan, row, playing);
  if (row < kLandingStart) return c;
  const double s = rampFraction(row, kLandingStart, kLandingEnd);
  c.q = lerpJoints(rowAt(plan, kLandingStart).q, kLanding, s);
  c.qd = {};
  c.tau = {};
  c.abad_out = 0.2 * s;
  c.kp = 25;
  c.kd = 1.5;
  return c;
}

SagittalCommand frontJumpCommand(const CheetahPlan& plan, int row, bool playing) {
  constexpr int kFrontFoldStart = 240;               // leg_clearance_iteration_front
  constexpr int kRearFoldStart = 600, kRearFoldEnd = 610;  // leg_clearance_iteration, leg_ramp_iteration
  constexpr int kLandingStart = 610, kLandingEnd = 700;    // tuck_iteration, ramp_end_iteration
  const double kFrontHipFloor = -M_PI / 2.2;
  const SagittalJoints kFolded{-2.3, 2.5, -1.25, 2.5};  // front legs in, then rear legs in
  const SagittalJoints kLanding{-0.45, 1.3, -0.45, 1.3};
  SagittalCommand c = playedRow(plan, row, playing);
  if (c.q.front_hip < kFrontHipFloor) {
    c.q.front_hip = kFrontHipFloor;
    c.qd.front_hip = 0;
    c.tau.front_hip = 0;
  }
  if (row >= kFrontFoldStart && row <= kRearFoldStart) {
    c.q.front_hip = kFolded.front_hip, c.q.front_knee = kFolded.front_knee;
    c.qd.front_hip = c.qd.front_knee = 0;
    c.tau.front_hip = c.tau.front_knee = 0;
  }
  if (row >= kRearFoldStart && row < kLandingStart) {
    const double s = rampFraction(row, kRearFoldStart, kRearFoldEnd);
    SagittalJoints from = rowAt(plan, kLandingStart).q;
    from.front_hip = kFolded.front_hip, from.front_knee = kFolded.front_knee;
    c.q = lerpJoints(from, kFolded, s);
    c.qd = {};
    c.tau = {};
    c.abad_out = 0.2 * s;
  } else if (row >= kLandingStart) {
    c.q = lerpJoints(kFolded, kLanding, rampFraction(row, kLandingStart, kLandingEnd));
    c.qd = {};
    c.tau = {};
    c.abad_out = 0.2;
    c.kp = 20;
    c.kd = 2;
  }
  return c;
}

SagittalCommand cheetahCommand(CheetahMotion motion, const CheetahPlan& plan, int row, bool playing) {
  return motion == CheetahMotion::kBackFlip ? backFlipCommand(plan, row, playing)
                                            : frontJumpCommand(plan, row, playing);
}

double kneeGainScale(const RobotModel& robot) {
  const double belt = robot.gear_ratio[kKnee] / robot.gear_ratio[kHip];
  return belt * belt;
}

void toJointCommands(const SagittalCommand& s, JointCommands* out, double knee_gain_scale) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const bool front = frontSign(leg) > 0;
    const int a = jointIndex(leg, kAbad), h = jointIndex(leg, kHip), k = jointIndex(leg, kKnee);
    out->q_des[a] = sideSign(leg) * s.abad_out;
    out->q_des[h] = front ? s.q.front_hip : s.q.rear_hip;
    out->q_des[k] = front ? s.q.front_knee : s.q.rear_knee;
    out->qd_des[a] = 0;
    out->qd_des[h] = front ? s.qd.front_hip : s.qd.rear_hip;
    out->qd_des[k] = front ? s.qd.front_knee : s.qd.rear_knee;
    out->tau_ff[a] = 0;
    out->tau_ff[h] = front ? s.tau.front_hip : s.tau.rear_hip;
    out->tau_ff[k] = front ? s.tau.front_knee : s.tau.rear_knee;
  }
  out->kp.fill(s.kp);
  out->kd.fill(s.kd);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    out->kp[jointIndex(leg, kKnee)] *= knee_gain_scale;
    out->kd[jointIndex(leg, kKnee)] *= knee_gain_scale;
  }
}

namespace {

// Stand -> (request) entry hold -> preparation crouch -> play -> landing hold -> RecoveryStand ramp -> landed.
enum class Phase { kStand, kEntry, kPreparation, kPlay, kRecovery, kLanded, kDamping };

const char* phaseName(Phase p) {
  switch (p) {
    case Phase::kStand: return "stand";
    case Phase::kEntry: return "entry";
    case Phase::kPreparation: return "preparation";
    case Phase::kPlay: return "play";
    case Phase::kRecovery: return "recovery_stand";
    case Phase::kLanded: return "landed";
    case Phase::kDamping: return "damping";
  }
  return "?";
}

class CheetahReferenceController final : public LoopController {
 public:
  CheetahReferenceController(const RobotModel& robot, CheetahMotion motion, const CheetahPlan* plan,
                             const CheetahRunConfig& c)
      : motion_(motion), plan_(plan), c_(c), stand_(robot.standJointVector()),
        knee_scale_(c.knee_gains_at_motor ? kneeGainScale(robot) : 1.0),
        rows_per_tick_(static_cast<int>(std::ceil(c.dt * 1000.0 - 1e-9))),
        preparation_rows_(motion == CheetahMotion::kBackFlip ? c.back_flip_preparation_rows
                                                              : c.front_jump_preparation_rows) {}

  std::string name() const override { return std::string("cheetah_software_") + cheetahMotionName(motion_); }
  double dt() const override { return c_.dt; }
  LoopStage stage() const override {
    switch (phase_) {
      case Phase::kStand: return LoopStage::kStanding;
      case Phase::kLanded: return LoopStage::kLanded;
      case Phase::kDamping: return LoopStage::kFault;
      default: return LoopStage::kJumping;
    }
  }
  std::string fault() const override { return fault_; }
  std::string detail() const override { return phaseName(phase_); }
  double touchdownTime() const override { return -1; }  // the laws are timed: they detect no touchdown
  double planStartTime() const override { return plan_start_; }
  bool standUp(std::string*) override { return true; }
  bool readyToJump() const override { return phase_ == Phase::kStand && quiet_time_ >= c_.ready_time; }
  bool requestJump(const JumpTask&, std::string* why) override {
    if (!plan_ || plan_->rows.empty()) return *why = "no plan", false;
    if (!readyToJump()) return *why = "not standing quietly", false;
    enter(Phase::kEntry, 0);
    return true;
  }

  void tick(const RobotSensors& s, bool ok, JointCommands* cmd) override {
    if (!ok || phase_ == Phase::kDamping) return damp(ok ? fault_ : "sensors failed", cmd);
    switch (phase_) {
      case Phase::kStand: return stand(s, cmd);
      case Phase::kEntry: return entry(s, cmd);
      case Phase::kPreparation:
      case Phase::kPlay: return play(s, cmd);
      case Phase::kRecovery:
      case Phase::kLanded: return recover(s, cmd);
      case Phase::kDamping: return;
    }
  }

 private:
  void enter(Phase p, double t) {
    phase_ = p;
    phase_start_ = t;
    phase_ticks_ = 0;
  }

  void damp(const std::string& why, JointCommands* cmd) {
    if (phase_ != Phase::kDamping) fault_ = why;
    phase_ = Phase::kDamping;
    *cmd = JointCommands{};
    cmd->kd.fill(1.0);
  }

  void holdPosture(const JointVector& q, double kp, double kd, JointCommands* cmd) const {
    cmd->q_des = q;
    cmd->qd_des.fill(0);
    cmd->tau_ff.fill(0);
    cmd->kp.fill(kp);
    cmd->kd.fill(kd);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      cmd->kp[jointIndex(leg, kKnee)] *= knee_scale_;
      cmd->kd[jointIndex(leg, kKnee)] *= knee_scale_;
    }
  }

  void stand(const RobotSensors& s, JointCommands* cmd) {
    holdPosture(stand_, c_.stand_kp, c_.stand_kd, cmd);
    double max_qd = 0;
    for (double v : s.qd) max_qd = std::max(max_qd, std::abs(v));
    quiet_time_ = max_qd < 0.5 ? quiet_time_ + c_.dt : 0.0;
  }

  void entry(const RobotSensors& s, JointCommands* cmd) {
    if (phase_ticks_ == 0) q_entry_ = s.q;
    holdPosture(q_entry_, c_.entry_kp, c_.entry_kd, cmd);
    if (++phase_ticks_ >= c_.entry_ticks) {
      enter(Phase::kPreparation, s.time);
      preparation_count_ = 0;
      row_ = 0;
    }
  }

  // DataReadCtrl's clock: the preparation counts plan rows at rows_per_tick while holding row 0; the tick that finds
  // the count complete plays row 0 with feed-forward, and every tick after advances rows_per_tick rows.
  void play(const RobotSensors& s, JointCommands* cmd) {
    const bool playing = preparation_count_ >= preparation_rows_;
    if (!playing) {
      preparation_count_ += rows_per_tick_;
      row_ = 0;
    } else if (phase_ == Phase::kPreparation) {
      enter(Phase::kPlay, s.time);
      plan_start_ = s.time;
    }
    toJointCommands(cheetahCommand(motion_, *plan_, row_, playing), cmd, knee_scale_);
    if (playing) row_ += rows_per_tick_;
    const double plan_end = plan_start_ + plan_->duration();
    if (playing && s.time >= plan_end + c_.landing_hold) startRecovery(s);
  }

  void startRecovery(const RobotSensors& s) {
    const Vec3 up = s.orientation * Vec3::UnitZ();
    if (up.z() < 0) {
      fault_ = "upside down when switching to RecoveryStand";
      phase_ = Phase::kDamping;
      return;
    }
    q_recovery_start_ = s.q;
    enter(Phase::kRecovery, s.time);
  }

  // FSM_State_RecoveryStand's stand-up: linear ramp from where the joints are to the stand, then settle.
  void recover(const RobotSensors& s, JointCommands* cmd) {
    const double t = s.time - phase_start_;
    const double b = std::clamp(t / c_.standup_ramp, 0.0, 1.0);
    JointVector q{};
    for (int i = 0; i < kNumJoints; ++i) q[i] = lerp(q_recovery_start_[i], stand_[i], b);
    holdPosture(q, c_.stand_kp, c_.stand_kd, cmd);
    if (phase_ == Phase::kRecovery && t >= c_.standup_ramp + c_.standup_settle) phase_ = Phase::kLanded;
  }

  CheetahMotion motion_;
  const CheetahPlan* plan_;
  CheetahRunConfig c_;
  JointVector stand_;
  double knee_scale_;
  int rows_per_tick_;
  int preparation_rows_;
  Phase phase_ = Phase::kStand;
  double phase_start_ = 0, plan_start_ = -1, quiet_time_ = 0;
  int phase_ticks_ = 0, preparation_count_ = 0, row_ = 0;
  JointVector q_entry_{}, q_recovery_start_{};
  std::string fault_;
};

// Height of B above flat ground with the legs in the sagittal posture (front and rear averaged), body level.
double levelHeight(const LegKinematics& kin, const RobotModel& robot, double front_hip, double front_knee,
                   double rear_hip, double rear_knee) {
  const double front = -kin.footInBody(kFL, Vec3(0, front_hip, front_knee)).z();
  const double rear = -kin.footInBody(kRL, Vec3(0, rear_hip, rear_knee)).z();
  return 0.5 * (front + rear) + robot.foot_radius;
}

// Forward shift of B over planted feet from the stand to a crouch (front and rear averaged).
double crouchShift(const LegKinematics& kin, const RobotModel& robot, const SagittalJoints& crouch) {
  double shift = 0;
  for (int leg : {kFL, kRL}) {
    const bool front = leg == kFL;
    const Vec3 q(0, front ? crouch.front_hip : crouch.rear_hip, front ? crouch.front_knee : crouch.rear_knee);
    shift += 0.5 * (kin.footInHipFrame(leg, robot.standJointAngles(leg)).x() - kin.footInHipFrame(leg, q).x());
  }
  return shift;
}

}  // namespace

std::unique_ptr<LoopController> makeCheetahReferenceController(const RobotModel& robot, CheetahMotion motion,
                                                               const CheetahPlan* plan, const CheetahRunConfig& config) {
  return std::make_unique<CheetahReferenceController>(robot, motion, plan, config);
}

JumpTask cheetahReferenceTask(const RobotModel& robot, CheetahMotion motion, const CheetahPlan& plan) {
  JumpTask task = defaultTask(motion == CheetahMotion::kBackFlip ? JumpFamily::kBackFlip : JumpFamily::kFrontJump);
  if (plan.rows.empty()) return task;
  const LegKinematics kin(robot);
  const CheetahPlanRow& first = plan.rows.front();
  const CheetahPlanRow& last = plan.rows.back();
  const SagittalCommand landing = cheetahCommand(motion, plan, 1 << 20, true);  // the ramp's end
  const double z0 = levelHeight(kin, robot, first.q.front_hip, first.q.front_knee, first.q.rear_hip, first.q.rear_knee);
  const double z_land = levelHeight(kin, robot, landing.q.front_hip, landing.q.front_knee, landing.q.rear_hip,
                                    landing.q.rear_knee);
  // z0 + z + vz t - g t^2 / 2 = z_land, the later root.
  const double g = robot.gravity, drop = z0 + last.z - z_land;
  const double t = std::max(0.0, (last.z_rate + std::sqrt(std::max(0.0, last.z_rate * last.z_rate + 2 * g * drop))) / g);
  task.distance = crouchShift(kin, robot, first.q) + last.x + last.x_rate * t;
  if (motion == CheetahMotion::kFrontJump && task.distance <= 0) task.distance = 1e-3;  // validateTask's sign
  return task;
}

bool cheetahPlanLanded(const JumpMetrics& m, double orientation_tolerance) {
  return m.jumped && m.non_foot_contacts == 0 && m.stood_after &&
         m.landing_orientation_error_rad <= orientation_tolerance;
}

CheetahRunResult runCheetahReference(const RobotModel& robot, const SimConfig& sim_config, CheetahMotion motion,
                                     const CheetahPlan& plan, const CheetahRunConfig& config) {
  CheetahRunResult out;
  out.task = cheetahReferenceTask(robot, motion, plan);
  MujocoPlant plant(robot, sim_config, &out.task);
  auto controller = makeCheetahReferenceController(robot, motion, &plan, config);
  RunOptions opt;
  const int prep = motion == CheetahMotion::kBackFlip ? config.back_flip_preparation_rows
                                                       : config.front_jump_preparation_rows;
  opt.max_jump_time = prep * CheetahPlan::kRowPeriod + plan.duration() + config.landing_hold + config.standup_ramp +
                      config.standup_settle + 1.0;
  opt.record_rate_hz = 1.0 / config.dt;
  out.metrics = runClosedLoop(plant, *controller, out.task, opt, &out.log);
  for (const RunSample& s : out.log.samples)
    for (int i = 0; i < kNumJoints; ++i)
      out.peak_torque_by_joint[i % 3] = std::max(out.peak_torque_by_joint[i % 3], std::abs(s.tau[i]));
  out.landed = cheetahPlanLanded(out.metrics, opt.orientation_tolerance);
  const int onsets = std::min(plant.contactOnsetCount(), MujocoPlant::kMaxContactOnsets);
  for (int i = 0; i < onsets; ++i) {
    const ContactOnset& c = plant.contactOnset(i);
    const std::string pair = plant.contactOnsetName(c);
    const double t = c.time - out.log.plan_start_time;
    auto it = std::find_if(out.contact_spans.begin(), out.contact_spans.end(),
                           [&](const CheetahRunResult::ContactSpan& s) { return s.pair == pair; });
    if (it == out.contact_spans.end()) {
      out.contact_spans.push_back({pair, 1, t, t});
    } else {
      ++it->onsets;
      it->first = std::min(it->first, t);
      it->last = std::max(it->last, t);
    }
  }
  return out;
}

}  // namespace jump::sim
