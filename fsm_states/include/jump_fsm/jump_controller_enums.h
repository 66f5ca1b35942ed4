#pragma once
// Control modes, FSM states, operating modes and jump stages of the controller, with their names. Each name
// table is one array in names.cpp; the *FromName functions match a name exactly (never a number).
#include <optional>
#include <string>
#include <vector>

namespace jump::fsm {

// Control modes a user asks for. Numbers are Cheetah-Software's control_mode values where it has the
// state (K_PASSIVE 0, K_STAND_UP 1, K_BALANCE_STAND 3, K_BACKFLIP 9 = the offline-trajectory jump slot);
// kDamping (e-stop) has no Cheetah-Software control mode (there it is the ESTOP operating mode).
enum class ControlMode : int {
  kPassive = 0,
  kStandUp = 1,
  kBalanceStand = 3,
  kJump = 9,
  kDamping = 99,
};
const char* controlModeName(ControlMode m);
// Accepts the numeric values above; false for anything else.
bool controlModeFromInt(int value, ControlMode* mode);
// "passive", "stand_up", "balance_stand", "jump", "damping": exactly (no other spelling, no number).
std::optional<ControlMode> controlModeFromName(const std::string& name);
std::vector<std::string> controlModeNames();

// The FSM's states (Cheetah-Software FSM_StateName, the subset we implement).
enum class FsmStateName : int { kPassive = 0, kStandUp = 1, kBalanceStand = 3, kJump = 9, kDamping = 99 };
const char* fsmStateName(FsmStateName s);
// "PASSIVE", "STAND_UP", "BALANCE_STAND", "JUMP", "DAMPING": exactly.
std::optional<FsmStateName> fsmStateFromName(const std::string& name);
std::vector<std::string> fsmStateNames();

// Cheetah-Software FSM_OperatingMode.
enum class OperatingMode : int { kNormal = 0, kTransitioning = 1, kEStop = 2 };
const char* operatingModeName(OperatingMode m);

// Sub-phase of the jump state (kIdle outside it).
enum class JumpStage : int {
  kIdle = 0,
  kBlend = 1,      // from the stand to the trajectory's first frame
  kStance = 2,     // playing the planned push (phases 1, 2)
  kFlight = 3,     // after planned take-off: tuck (plan's or configuration's)
  kUntuck = 4,     // ~0.15 s before planned touchdown: into the landing posture
  kLanding = 5,    // touchdown detected: landing gains + Eq. 16 low-pass into the stand
  kSettle = 6,     // landed, holding the stand until it is quiet, then hand over to BalanceStand
};
const char* jumpStageName(JumpStage s);

}  // namespace jump::fsm
