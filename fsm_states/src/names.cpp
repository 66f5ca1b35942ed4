#include "jump_fsm/jump_controller_enums.h"

namespace jump::fsm {
namespace {

template <class E>
struct NameOf {
  E value;
  const char* name;
};
constexpr NameOf<ControlMode> kControlModes[] = {{ControlMode::kPassive, "passive"},
                                                 {ControlMode::kStandUp, "stand_up"},
                                                 {ControlMode::kBalanceStand, "balance_stand"},
                                                 {ControlMode::kJump, "jump"},
                                                 {ControlMode::kDamping, "damping"}};
constexpr NameOf<FsmStateName> kFsmStates[] = {{FsmStateName::kPassive, "PASSIVE"},
                                               {FsmStateName::kStandUp, "STAND_UP"},
                                               {FsmStateName::kBalanceStand, "BALANCE_STAND"},
                                               {FsmStateName::kJump, "JUMP"},
                                               {FsmStateName::kDamping, "DAMPING"}};

template <class E, size_t N>
const char* nameIn(const NameOf<E> (&table)[N], E value, const char* unknown) {
  for (const auto& e : table)
    if (e.value == value) return e.name;
  return unknown;
}
template <class E, size_t N>
std::optional<E> valueIn(const NameOf<E> (&table)[N], const std::string& name) {
  for (const auto& e : table)
    if (name == e.name) return e.value;
  return std::nullopt;
}
template <class E, size_t N>
std::vector<std::string> namesIn(const NameOf<E> (&table)[N]) {
  std::vector<std::string> out;
  for (const auto& e : table) out.push_back(e.name);
  return out;
}

}  // namespace

const char* controlModeName(ControlMode m) { return nameIn(kControlModes, m, "unknown"); }
std::optional<ControlMode> controlModeFromName(const std::string& name) { return valueIn(kControlModes, name); }
std::vector<std::string> controlModeNames() { return namesIn(kControlModes); }

bool controlModeFromInt(int value, ControlMode* mode) {
  switch (value) {
    case 0: *mode = ControlMode::kPassive; return true;
    case 1: *mode = ControlMode::kStandUp; return true;
    case 3: *mode = ControlMode::kBalanceStand; return true;
    case 9: *mode = ControlMode::kJump; return true;
    case 99: *mode = ControlMode::kDamping; return true;
    default: return false;
  }
}

const char* fsmStateName(FsmStateName s) { return nameIn(kFsmStates, s, "UNKNOWN"); }
std::optional<FsmStateName> fsmStateFromName(const std::string& name) { return valueIn(kFsmStates, name); }
std::vector<std::string> fsmStateNames() { return namesIn(kFsmStates); }

const char* operatingModeName(OperatingMode m) {
  switch (m) {
    case OperatingMode::kNormal: return "NORMAL";
    case OperatingMode::kTransitioning: return "TRANSITIONING";
    case OperatingMode::kEStop: return "ESTOP";
  }
  return "UNKNOWN";
}

const char* jumpStageName(JumpStage s) {
  switch (s) {
    case JumpStage::kIdle: return "idle";
    case JumpStage::kBlend: return "blend";
    case JumpStage::kStance: return "stance";
    case JumpStage::kFlight: return "flight";
    case JumpStage::kUntuck: return "untuck";
    case JumpStage::kLanding: return "landing";
    case JumpStage::kSettle: return "settle";
  }
  return "unknown";
}

}  // namespace jump::fsm
