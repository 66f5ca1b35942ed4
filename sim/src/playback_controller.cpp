#include "jump_sim/playback_controller.h"

#include <cmath>

#include "jump/interpolation.h"
#include "jump/leg_kinematics.h"

namespace jump::sim {
namespace {

enum class Sub { kStand, kBlend, kPush, kFlight, kLanding, kLanded, kDamping };
const char* subName(Sub s) {
  switch (s) {
    case Sub::kStand: return "stand";
    case Sub::kBlend: return "blend";
    case Sub::kPush: return "push";
    case Sub::kFlight: return "flight";
    case Sub::kLanding: return "landing";
    case Sub::kLanded: return "landed";
    case Sub::kDamping: return "damping";
  }
  return "?";
}

class PlaybackController final : public LoopController {
 public:
  PlaybackController(const RobotModel& robot, const PlaybackConfig& c, const Trajectory* traj)
      : robot_(robot), kin_(robot), c_(c), traj_(traj), stand_(robot.standJointVector()) {}

  std::string name() const override { return "playback"; }
  double dt() const override { return c_.dt; }
  LoopStage stage() const override {
    switch (sub_) {
      case Sub::kStand: return LoopStage::kStanding;
      case Sub::kLanded: return LoopStage::kLanded;
      case Sub::kDamping: return LoopStage::kFault;
      default: return LoopStage::kJumping;
    }
  }
  std::string fault() const override { return fault_; }
  std::string detail() const override { return subName(sub_); }
  double touchdownTime() const override { return touchdown_time_; }
  double planStartTime() const override { return plan_start_; }
  bool standUp(std::string*) override { return true; }
  bool readyToJump() const override { return sub_ == Sub::kStand && quiet_time_ >= c_.ready_time; }
  bool requestJump(const JumpTask& task, std::string* why) override {
    if (!traj_ || traj_->frames.empty()) return *why = "no trajectory", false;
    if (!readyToJump()) return *why = "not standing quietly", false;
    task_ = task;
    pending_ = true;
    return true;
  }

  void tick(const RobotSensors& s, bool ok, JointCommands* cmd) override {
    time_ = s.time;
    if (!ok || sub_ == Sub::kDamping) {
      if (sub_ != Sub::kDamping) fault_ = "sensors failed";
      sub_ = Sub::kDamping;
      *cmd = JointCommands{};
      cmd->kd.fill(1.0);
      return;
    }
    switch (sub_) {
      case Sub::kStand:
      case Sub::kLanded: standTick(s, cmd); break;
      case Sub::kBlend: blendTick(cmd); break;
      case Sub::kPush:
      case Sub::kFlight: playTick(s, cmd); break;
      case Sub::kLanding: landingTick(cmd); break;
      case Sub::kDamping: break;
    }
  }

 private:
  // Holds the stand; a pending jump starts the blend into the first frame.
  void standTick(const RobotSensors& s, JointCommands* cmd) {
    setGains(cmd, c_.stand_kp, c_.stand_kd);
    cmd->q_des = stand_;
    cmd->qd_des.fill(0);
    cmd->tau_ff.fill(0);
    double max_qd = 0;
    for (double v : s.qd) max_qd = std::max(max_qd, std::abs(v));
    quiet_time_ = max_qd < 0.5 ? quiet_time_ + c_.dt : 0.0;
    if (pending_ && sub_ == Sub::kStand) {
      pending_ = false;
      sub_ = Sub::kBlend;
      t0_ = time_;
      q_blend_start_ = s.q;
    }
  }

  void blendTick(JointCommands* cmd) {
    const double a = smoothstep((time_ - t0_) / c_.blend_duration);
    const TrajectoryFrame& f0 = traj_->frames.front();
    setGains(cmd, c_.stance_kp, c_.stance_kd);
    for (int i = 0; i < kNumJoints; ++i) {
      cmd->q_des[i] = lerp(q_blend_start_[i], f0.q[i], a);
      cmd->qd_des[i] = 0;
      cmd->tau_ff[i] = a * f0.tau_ff[i];
    }
    if (time_ - t0_ >= c_.blend_duration) {
      sub_ = Sub::kPush;
      t0_ = time_;
      plan_start_ = time_;
    }
  }

  // The push plays the frames; the flight follows them until touchdown is detected.
  void playTick(const RobotSensors& s, JointCommands* cmd) {
    const double t = time_ - t0_;
    traj_->sample(t, &frame_);
    if (sub_ == Sub::kPush && t >= traj_->info.takeoff_time) {
      sub_ = Sub::kFlight;
      q_takeoff_ = s.q;
    }
    if (sub_ == Sub::kPush) {
      setGains(cmd, c_.stance_kp, c_.stance_kd);
      cmd->q_des = frame_.q;
      cmd->qd_des = frame_.qd;
      cmd->tau_ff = frame_.tau_ff;
      return;
    }
    flightCommand(t, cmd);
    // Armed late in the flight: swinging legs load the joints too.
    const double armed = std::max(traj_->info.takeoff_time + c_.min_flight_time,
                                  traj_->info.touchdown_time - c_.touchdown_arm_lead);
    if (t > armed && touchdown(s)) {
      sub_ = Sub::kLanding;
      touchdown_time_ = t;
      t_land_ = time_;
      q_land_start_ = s.q;
      q_filtered_ = s.q;
    }
  }

  void landingTick(JointCommands* cmd) {
    const double tl = time_ - t_land_;
    const double b = smoothstep(tl / c_.landing_blend_duration);
    const double alpha = std::exp(-c_.dt / c_.landing_time_constant);  // Eq. 16
    for (int i = 0; i < kNumJoints; ++i) {
      const double target = lerp(q_land_start_[i], stand_[i], b);
      q_filtered_[i] = alpha * q_filtered_[i] + (1 - alpha) * target;
      cmd->q_des[i] = q_filtered_[i];
      cmd->qd_des[i] = 0;
      cmd->tau_ff[i] = 0;
    }
    setGains(cmd, c_.landing_kp, c_.landing_kd);
    if (tl > c_.landing_blend_duration + 0.3) sub_ = Sub::kLanded;
  }

  void setGains(JointCommands* cmd, const Vec3& kp, const Vec3& kd) const {
    for (int i = 0; i < kNumJoints; ++i) {
      cmd->kp[i] = kp[i % 3];
      cmd->kd[i] = kd[i % 3];
    }
  }

  void flightCommand(double t, JointCommands* cmd) {
    setGains(cmd, c_.flight_kp, c_.flight_kd);
    cmd->tau_ff.fill(0);
    cmd->qd_des.fill(0);
    if (!(c_.tuck_for_flips && isFlip(task_.family))) {
      cmd->q_des = frame_.q;
      cmd->qd_des = frame_.qd;
      return;
    }
    const double t_to = traj_->info.takeoff_time, t_td = traj_->info.touchdown_time;
    const double tuck = smoothstep((t - t_to) / c_.tuck_ramp);
    const double untuck = smoothstep((t - (t_td - c_.untuck_lead)) / c_.tuck_ramp);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const bool front = frontSign(leg) > 0;
      Vec3 qt = front ? c_.tuck_front_q : c_.tuck_rear_q;
      Vec3 ql = front ? c_.landing_front_q : c_.landing_rear_q;
      qt.x() *= sideSign(leg);
      ql.x() *= sideSign(leg);
      for (int j = 0; j < 3; ++j) {
        const int i = jointIndex(leg, j);
        const double tucked = lerp(q_takeoff_[i], qt[j], tuck);
        cmd->q_des[i] = lerp(tucked, ql[j], untuck);
      }
    }
  }

  // Any foot pushing down: vertical ground force estimated from the measured joint torques.
  bool touchdown(const RobotSensors& s) const {
    const Mat3 R = s.orientation.toRotationMatrix();
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 q = legJoints(s.q, leg);
      const Vec3 tau = legJoints(s.tau_est, leg);
      const Mat3 J = kin_.jacobian(leg, q);
      if (std::abs(J.determinant()) < 1e-6) continue;
      // tau = -J^T f  =>  f = -J^-T tau (ground on foot, body axes).
      const Vec3 f_B = -J.transpose().inverse() * tau;
      if ((R * f_B).z() > c_.touchdown_force) return true;
    }
    return false;
  }

  RobotModel robot_;
  LegKinematics kin_;
  PlaybackConfig c_;
  const Trajectory* traj_;
  JointVector stand_;
  JumpTask task_;
  Sub sub_ = Sub::kStand;
  bool pending_ = false;
  double time_ = 0, t0_ = 0, plan_start_ = -1, t_land_ = 0, quiet_time_ = 0, touchdown_time_ = -1;
  JointVector q_blend_start_{}, q_takeoff_{}, q_land_start_{}, q_filtered_{};
  TrajectoryFrame frame_;
  std::string fault_;
};

}  // namespace

std::unique_ptr<LoopController> makePlaybackController(const RobotModel& robot, const PlaybackConfig& config,
                                                       const Trajectory* trajectory) {
  return std::make_unique<PlaybackController>(robot, config, trajectory);
}

}  // namespace jump::sim
