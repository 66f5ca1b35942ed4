#pragma once
// The jump's events as the physics shows them, tick by tick of a closed-loop run: the rotation about the
// family's axis, the peak torque, forbidden-contact onsets, the feet's slip in the push, take-off and
// touchdown. It reads the plant only, never the controller's own estimate, so the judge (jump_judge.h) holds
// the controller to what happened.
#include <array>

#include "jump/jump_task.h"
#include "jump_sim/jump_run.h"
#include "jump_sim/mujoco_plant.h"

namespace jump::sim {

// A take-off counts once no foot has touched the world for this long (a foot bouncing off the ground in
// the push is no take-off).
constexpr double kTakeoffConfirmTime = 0.01;  // s

// Index of the world axis a family rotates about: x (roll) for frontal, z for the spin, else y.
int rotationAxis(JumpFamily family);

// Feet touching the world in `st`.
int feetDown(const PlantState& st);

class JumpEventDetector {
 public:
  JumpEventDetector(JumpFamily family, double dt);

  // One control tick: `st` is the plant's state after it, `plan_start` the back-end time of the first
  // planned frame (< 0 before the jump started). Writes the events into `m` (peak torque, contacts, slip,
  // take-off and touchdown fields, jumped).
  void observe(const MujocoPlant& plant, const PlantState& st, double plan_start, JumpMetrics* m);

  int axis() const { return axis_; }
  double rotation() const { return rotation_; }  // rad, continuous rotation about the axis so far

 private:
  void readContactOnsets(const MujocoPlant& plant, JumpMetrics* m);
  void observePush(const PlantState& st, double plan_start, double rate, int feet_down, JumpMetrics* m);
  void observeFlight(const PlantState& st, double plan_start, double rate, int feet_down, JumpMetrics* m);

  int axis_;
  double dt_;
  double rotation_ = 0;
  int seen_onsets_ = 0;  // plant contact onsets already counted
  bool airborne_ = false, touched_ = false;
  double airborne_since_ = -1;
  std::array<double, kNumLegs> stance_slip_{};
};

}  // namespace jump::sim
