#pragma once
// Public façade of the jump controller: the only header a back end (MuJoCo, CAN, tests) needs.
//
// JumpController owns a Cheetah-Software-style ControlFSM (states Passive, StandUp, BalanceStand, Jump,
// Damping), its LegController and a state estimator. One control tick = runOnce(): sensors in, joint
// commands out, no heap allocation and no I/O. Commands (control mode, jump requests) arrive between ticks
// from the same thread (jump_ctrl polls LCM between ticks); the class is not thread-safe.
//
// Units SI, angles rad, durations in seconds (never ticks): the control period comes from the config.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "jump/jump_task.h"
#include "jump/robot_bridge.h"
#include "jump/robot_model.h"
#include "jump/trajectory_library.h"
#include "jump_fsm/controller_config.h"
#include "jump_fsm/controller_data.h"
#include "jump_fsm/jump_controller_enums.h"

namespace jump::fsm {

// Everything a status message reports. Strings are copies made by status() (outside the loop).
struct JumpStatus {
  double time = 0;                          // s, back-end clock of the last tick
  uint64_t ticks = 0;                       // control ticks run
  ControlMode control_mode = ControlMode::kPassive;   // requested mode
  FsmStateName state = FsmStateName::kPassive;        // current state
  OperatingMode operating_mode = OperatingMode::kNormal;
  JumpStage stage = JumpStage::kIdle;
  double stage_time = 0;                    // s since the jump started (0 outside the jump)
  uint32_t accepted_sequence = 0;           // sequence number of the last accepted jump command (0 = none)
  uint32_t last_sequence_seen = 0;          // highest sequence number processed (accepted or refused)
  uint32_t refused_sequence = 0;            // sequence number of the last refused request
  std::string last_refusal;                 // why the last request or jump start was refused ("" = none)
  std::string fault;                        // why the controller went to damping ("" = no fault)
  std::string selected_entry;               // library entry id of the current / last jump
  double selection_distance = 0;            // normalised task distance of that entry
  bool touchdown_detected = false;          // of the current / last jump
  double touchdown_time = 0;                // s since the jump start, measured
  double planned_touchdown_time = 0;        // s since the jump start, from the plan
  uint32_t jumps_completed = 0;             // landed and handed over to BalanceStand
  uint32_t requests_accepted = 0;
  uint32_t requests_refused = 0;
  bool standing = false;                    // the stand check passes right now
  std::string stop_latched;                 // a stop asked for during the jump and held until its landing ends:
                                            // "passive" or "damping" as asked for ("" = none); then damping
};

class JumpController {
 public:
  // `library` may be null (every jump request is then refused) and must outlive the controller.
  JumpController(const RobotModel& model, const ControllerConfig& config, const TrajectoryLibrary* library);
  ~JumpController();
  JumpController(const JumpController&) = delete;
  JumpController& operator=(const JumpController&) = delete;

  // One control tick: estimate state, run the FSM (with its safety checks), write commands. No heap
  // allocation, no I/O. A null/failed read is reported by passing sensors_ok = false: the FSM goes to
  // damping. `commands` is always fully written.
  void runOnce(const RobotSensors& sensors, JointCommands* commands, bool sensors_ok = true);

  // Asks for a control mode. Refused (false, *why says why, nothing changes) when the FSM cannot go there
  // from its current state (e.g. BalanceStand from Passive without StandUp, anything but Passive/Damping
  // during a jump, leaving Damping to anything but Passive). kJump must come through requestJump().
  bool requestControlMode(ControlMode mode, std::string* why);

  // Asks for a jump. Refused (false, *why, nothing changes except the sequence bookkeeping) when: the family
  // is unknown, a target is NaN / infinite / out of the configured range, the sequence number is not greater
  // than the last one seen, a jump is pending or in progress, the robot is not in BalanceStand and
  // standing, or no library entry fits (or only uncertified ones and the config forbids them).
  // Accepted: the FSM enters the jump state at the next tick.
  bool requestJump(const JumpTask& task, uint32_t sequence, std::string* why);

  // Online planning (jump_ctrl online_planning): the checks of requestJump up to the library (sequence, task,
  // nothing pending, standing still) for a task that will be planned, with the sequence bookkeeping; nothing
  // starts. True when the task may be planned.
  bool admitOnlineJump(const JumpTask& task, uint32_t sequence, std::string* why);
  // Plays `trajectory` for `task` as the jump of command `sequence` (admitted by admitOnlineJump): refused like
  // requestJump when a jump is pending or in flight or the robot is not standing still. `trajectory` and
  // `entry` (its id is reported as selected_entry) must outlive the jump and stay valid until the next jump
  // is accepted.
  bool playPlannedJump(const JumpTask& task, uint32_t sequence, const Trajectory* trajectory, const LibraryEntry* entry,
                       std::string* why);

  // Records a jump command the caller found malformed before it could become a JumpTask (e.g. an LCM
  // message with a target off the family's axis): the same bookkeeping as a refusal in requestJump (a stale
  // sequence number is reported as such). Always returns false.
  bool rejectJump(uint32_t sequence, const std::string& reason, std::string* why);

  JumpStatus status() const;
  const ControllerConfig& config() const;
  const RobotModel& model() const;
  const TrajectoryLibrary* library() const;  // may be null
  double dt() const;  // s, control period (1 / config.control_rate_hz)

  // Read-only views for publishers (leg_control_data/command, state estimate). Valid after runOnce.
  const ControllerData& data() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Runs read -> runOnce -> write -> advance(dt) for `ticks` ticks (ticks < 0: until *stop), stopping early
// when *stop becomes true. A failed read is passed on (the controller damps) and the loop continues.
// Returns the number of ticks run.
long runControlLoop(RobotBridge& bridge, JumpController& controller, double dt, long ticks,
                    const std::atomic<bool>* stop = nullptr);

}  // namespace jump::fsm
