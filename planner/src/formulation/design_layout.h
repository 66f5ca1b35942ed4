// Where each variable of the design vector sits (docs/formulation.md, "Design vector"). TaskSetup makes one
// per task; the bounds are filled and the decoder reads by these names, so the order is stated only here.
#pragma once

#include <vector>

namespace jump::planner {

struct DesignLayout {
  static constexpr int kAbsent = -1;  // not part of this layout

  // Phase durations.
  int d1 = kAbsent, d2 = kAbsent, d3 = kAbsent;
  // State at T1 (canonical orientation; z1 relative to the stand height). Yaw: no u1, du1.
  int u1 = kAbsent, z1 = kAbsent, th1 = kAbsent, du1 = kAbsent, dz1 = kAbsent, dth1 = kAbsent;
  // Touchdown velocities at T3 (the pose is the task's). Yaw: no du3.
  int du3 = kAbsent, dz3 = kAbsent, dth3 = kAbsent;
  // Tuck depth of the flight posture (the front pair's with the obstacle swing).
  int tuck = kAbsent;
  // Planar shape amplitudes: phase-1 force (a1u, a1z), phase-2 force (a2u, a2z), phase-1 moment (a1th).
  int a1u = kAbsent, a1z = kAbsent, a2u = kAbsent, a2z = kAbsent, a1th = kAbsent;
  // Obstacle swing: rear pair's tuck depth, full-tuck hip angle and untuck lead per pair.
  int tuck_rear = kAbsent, hip_tuck_front = kAbsent, hip_tuck_rear = kAbsent, lead_front = kAbsent,
      lead_rear = kAbsent;
  int dim = 0;

  static bool has(int index) { return index != kAbsent; }
  bool hasShapes() const { return has(a1u); }
  bool hasMomentShape() const { return has(a1th); }
  bool hasObstacleSwing() const { return has(tuck_rear); }
  // The state at T1 and the touchdown velocities in the order of the config's bounds lists (s1, touchdown).
  std::vector<int> state1() const;
  std::vector<int> touchdown() const;

  // Planar families: 18 variables, 23 with the obstacle swing.
  static DesignLayout planar(bool obstacle_swing);
  // Yaw spin: 10 variables.
  static DesignLayout yaw();
};

inline std::vector<int> DesignLayout::state1() const {
  std::vector<int> s;
  for (int i : {u1, z1, th1, du1, dz1, dth1})
    if (has(i)) s.push_back(i);
  return s;
}

inline std::vector<int> DesignLayout::touchdown() const {
  std::vector<int> s;
  for (int i : {du3, dz3, dth3})
    if (has(i)) s.push_back(i);
  return s;
}

// Indices are handed out in order of assignment.
inline DesignLayout DesignLayout::planar(bool obstacle_swing) {
  DesignLayout l;
  int n = 0;
  l.d1 = n++, l.d2 = n++, l.d3 = n++;
  l.u1 = n++, l.z1 = n++, l.th1 = n++, l.du1 = n++, l.dz1 = n++, l.dth1 = n++;
  l.du3 = n++, l.dz3 = n++, l.dth3 = n++;
  l.tuck = n++;
  l.a1u = n++, l.a1z = n++, l.a2u = n++, l.a2z = n++, l.a1th = n++;
  if (obstacle_swing) {
    l.tuck_rear = n++, l.hip_tuck_front = n++, l.hip_tuck_rear = n++;
    l.lead_front = n++, l.lead_rear = n++;
  }
  l.dim = n;
  return l;
}

inline DesignLayout DesignLayout::yaw() {
  DesignLayout l;
  int n = 0;
  l.d1 = n++, l.d2 = n++, l.d3 = n++;
  l.z1 = n++, l.th1 = n++, l.dz1 = n++, l.dth1 = n++;
  l.dz3 = n++, l.dth3 = n++;
  l.tuck = n++;
  l.dim = n;
  return l;
}

}  // namespace jump::planner
