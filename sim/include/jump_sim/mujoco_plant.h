#pragma once
// The plain MuJoCo plant: a Mini Cheetah (and optionally a task's scene) stepped with given joint torques.
// It is what the RobotBridge (mujoco_bridge.h), the CAN motor emulators and the tests drive.
// Not thread-safe; one plant per thread. MuJoCo errors never exit the process: they mark the plant failed
// (failed(), error()) and step() returns false from then on. MuJoCo warnings (a singular inertia matrix, full
// contact or constraint buffers, bad numbers in qpos/qvel/qacc/ctrl, a full visual scene, the model compiler's
// warnings) are recorded (warnings()) and counted process-wide (mujocoWarningTotal()); the bad-number and
// full-buffer ones also fail the plant.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "jump/jump_task.h"
#include "jump/robot_bridge.h"
#include "jump/robot_model.h"
#include "jump_sim/sim_config.h"

struct mjModel_;
struct mjData_;

namespace jump::sim {

// One contact between a robot geom and the world (ground, obstacle, desk).
struct ContactPoint {
  int leg = -1;            // leg of the robot geom, -1 for the trunk
  bool is_foot = false;    // the robot geom is a foot sphere
  std::string robot_geom;  // e.g. "FR_foot", "RL_shank", "trunk"
  std::string world_geom;  // e.g. "ground", "obstacle0", "desk"; the other robot geom of a self contact
  Vec3 position_W = Vec3::Zero();
  Vec3 force_W = Vec3::Zero();  // N, force of the world on the robot
};

struct PlantState {
  double time = 0;                 // s
  Vec3 base_pos_W = Vec3::Zero();  // m, origin of B (trunk frame; the whole CoM at the stand)
  Quat base_quat = Quat::Identity();  // body -> world
  Vec3 base_vel_W = Vec3::Zero();  // m/s, velocity of B's origin, world
  Vec3 omega_B = Vec3::Zero();     // rad/s, body frame
  Vec3 accel_B = Vec3::Zero();     // m/s^2, IMU specific force in B (from the last step)
  Vec3 com_W = Vec3::Zero();       // m, whole-robot CoM
  Vec3 com_vel_W = Vec3::Zero();   // m/s, whole-robot CoM velocity
  Vec3 angular_momentum_W = Vec3::Zero();  // kg m^2/s, about the whole CoM
  JointVector q{}, qd{}, tau{};    // rad, rad/s, Nm (tau = torque applied in the last step)
  std::array<bool, kNumLegs> foot_contact{};  // foot touches the world
  std::array<Vec3, kNumLegs> foot_force_W{};  // N, total world force on each foot
  std::array<Vec3, kNumLegs> foot_pos_W{};    // m, foot sphere centres
  // m/s, horizontal speed of the foot's material point at its lowest point (the contact point when down):
  // zero while a foot rolls without slipping, the slip speed while it slides.
  std::array<double, kNumLegs> foot_slip_speed{};
  int non_foot_contact_count = 0;  // robot geoms other than feet touching the world now, and self contacts
};

// One onset of a forbidden contact, seen at a physics step: a non-foot robot geom touching the world, a self
// contact, or a foot on an obstacle. Geom ids of the compiled mjModel.
struct ContactOnset {
  double time = 0;     // s, start of the physics step that saw it
  int robot_geom = -1;
  int other_geom = -1; // world geom, or the second robot geom of a self contact
};

// Every MuJoCo warning any plant of this process has recorded so far (all threads), and the first
// MujocoPlant::kMaxWarningTexts distinct texts: what tests check (tests/support/mujoco_warning_guard.h fails a
// test that raised one).
long mujocoWarningTotal();
std::vector<std::string> mujocoWarningTexts();

class MujocoPlant {
 public:
  // Builds the MJCF from `robot` (mjcf_builder.h), loads it from memory and places the robot standing.
  // Throws jump::ConfigError when MuJoCo refuses the model.
  MujocoPlant(const RobotModel& robot, const SimConfig& config, const JumpTask* task = nullptr);
  ~MujocoPlant();
  MujocoPlant(const MujocoPlant&) = delete;
  MujocoPlant& operator=(const MujocoPlant&) = delete;

  // Robot at rest in the stand posture, level, feet just above the ground at B = (0, 0, standHeight).
  void resetToStand();
  // Sets the whole state (positions, orientation body->world, velocities: base linear in W, angular in B).
  void setState(const Vec3& base_pos_W, const Quat& base_quat, const JointVector& q, const Vec3& base_vel_W,
                const Vec3& omega_B, const JointVector& qd);

  // One physics step with joint torques `tau` (Nm, clamped to the motor limits). False once failed.
  bool step(const JointVector& tau);
  // One physics step applying the motor-driver law tau = tau_ff + kp (q_des - q) + kd (qd_des - qd),
  // clamped, computed from the state at the start of the step.
  bool stepPd(const JointCommands& commands);
  // The clamped PD torque for the current state.
  JointVector pdTorque(const JointCommands& commands) const;
  // Torque range [lo, hi] of each joint at its current speed: +-tau_max, or the motor's voltage limit
  // (torque_speed_limit in the sim config), which is asymmetric: less torque along the motion than against it.
  void torqueRange(JointVector* lo, JointVector* hi) const;

  // Forbidden-contact onsets latched at every physics step since the last reset (resetToStand, setState):
  // a pair (robot geom, other geom) counts once each time it starts touching. Fixed capacity, no allocation:
  // onsets beyond kMaxContactOnsets are counted but not stored.
  static constexpr int kMaxContactOnsets = 256;
  int contactOnsetCount() const { return onset_count_; }
  const ContactOnset& contactOnset(int i) const { return onsets_[i]; }  // i < min(count, kMaxContactOnsets)
  // "RR_shank/ground": the pair's geom names.
  std::string contactOnsetName(const ContactOnset& onset) const;

  // Perturbations of the compiled model (randomized certification, perturbation.h). Each acts until the plant
  // is destroyed; resetToStand keeps them.
  void setFriction(double mu);                 // sliding mu of every geom (a contact takes the larger of its two)
  void scaleTrunkMass(double factor);          // trunk mass and rotational inertia x factor
  void offsetTrunkCom(const Vec3& offset_B);   // m, trunk body's centre of mass moved in B
  void setTorqueScale(const JointVector& s);   // torque the motors make = s x the driver's torque
  // m: the landing surface sits this far above (> 0) or below the take-off surface. With a desk, the desk is
  // moved at once; without one the ground plane (the landing surface) is moved at the first physics step with
  // no robot-world contact after all four feet had been down, i.e. while the robot is in the air and cannot
  // feel the change. Obstacles stay where they are.
  void setLandingSurfaceOffset(double dz);
  double landingSurfaceOffset() const { return landing_offset_applied_; }  // m, applied so far (0 before)
  // m, start positions of the feet moved along x and y of B (z unchanged) from the stand footprint; the stand
  // posture solves the legs' IK for them. Applied by the next resetToStand.
  void setStanceOffsets(const std::array<Vec3, kNumLegs>& offsets_B);
  const JointVector& torqueScale() const { return torque_scale_; }
  mjModel_* mutableModel() { return model_; }  // tests

  PlantState state() const;
  void state(PlantState* out) const;  // no allocation
  std::vector<ContactPoint> contacts() const;

  double time() const;
  double timestep() const;
  // MuJoCo warnings since construction (resets keep them): one line per kind, "<what> (<MuJoCo's text>)", in
  // the order they first occurred; warningCount() counts every occurrence.
  static constexpr int kMaxWarningTexts = 32;
  const std::vector<std::string>& warnings() const { return warnings_; }
  long warningCount() const { return warning_count_; }
  bool failed() const { return failed_; }
  const std::string& error() const { return error_; }
  const RobotModel& robot() const { return robot_; }
  const SimConfig& config() const { return config_; }
  const std::string& mjcf() const { return mjcf_; }
  // Raw MuJoCo access (rendering, tests). The model/data stay owned by the plant.
  const mjModel_* mjModel() const { return model_; }
  mjData_* mjData() const { return data_; }

 private:
  bool checkAfterStep();
  void collectWarnings();
  void recordWarning(const std::string& what, const std::string& detail, long occurrences);
  void latchContacts(double t0);
  void refreshConstants();
  void shiftLandingSurfaceInFlight();
  RobotModel robot_;
  SimConfig config_;
  std::string mjcf_;
  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
  std::array<int, kNumJoints> qpos_adr_{}, dof_adr_{};
  std::array<int, kNumLegs> foot_geom_{};
  int trunk_body_ = -1;
  int accel_sensor_adr_ = -1;
  JointVector last_tau_{};
  JointVector torque_scale_{};
  std::vector<char> obstacle_geom_;  // per geom: a task obstacle (a foot on it is forbidden)
  // Forbidden pairs touching at the last physics step (codes robot_geom * ngeom + other_geom).
  static constexpr int kMaxTouching = 64;
  std::array<int, kMaxTouching> touching_{};
  int touching_count_ = 0;
  std::array<ContactOnset, kMaxContactOnsets> onsets_{};
  int onset_count_ = 0;
  std::array<Vec3, kNumLegs> stance_offsets_B_{};
  int ground_geom_ = -1, desk_geom_ = -1;
  double landing_offset_ = 0, landing_offset_applied_ = 0;
  bool feet_were_down_ = false;
  bool robot_touches_world_ = true;
  std::array<int, 8> warning_seen_{};  // mjData's per-kind warning counts already recorded (mjNWARNING = 8)
  std::vector<std::string> warnings_;
  long warning_count_ = 0;
  bool failed_ = false;
  std::string error_;
};

}  // namespace jump::sim
