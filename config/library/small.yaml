# Small pre-motion library: every family once or more, plus the paper's showcase tasks (back flip, left flip
# over a 27 cm obstacle, 30 cm window, 27 cm desk). Built by the MuJoCo demo when missing, and by tests with a
# tiny --budget-scale. Format: docs/library.md. Units SI, angles rad; distances along the family's axis
# (x forward for sagittal families, y left for frontal ones); obstacle extents in the same axis.
format: jump_library_spec
version: 1
name: small
robot: robot/mini_cheetah.yaml      # relative to config/
planner_config: planner/default.yaml
solver: lshade
budget: 30000                       # evaluations per task, times the group's budget_factor and --budget-scale
seed: 20220725                      # a task's seed = splitmix64(seed ^ FNV-1a(id)): ids decide seeds
restarts: 2                         # an infeasible search is planned again from up to 2 further seeds (docs/library.md)

groups:
  # Plain jumps: one sampled parameter -> an even grid including both ends.
  # 0.55 m is at the reach limit: its entry may plan infeasible (docs/results.md lists the infeasible entries).
  - {name: front_jump, family: front_jump, count: 3, distance: [0.3, 0.55], budget_factor: 2}
  - {name: rear_jump, family: rear_jump, count: 2, distance: [-0.4, -0.2]}
  - {name: left_jump, family: left_jump, count: 2, distance: [0.2, 0.38]}
  - {name: right_jump, family: right_jump, count: 2, distance: [-0.4, -0.2]}
  # Yaw spin: the yaw angle only (paper IV-B: no obstacles); both directions.
  - {name: yaw_spin_ccw, family: yaw_spin, count: 2, rotation: [1.571, 3.142], budget_factor: 1.5}
  - {name: yaw_spin_cw, family: yaw_spin, count: 1, rotation: -3.142, budget_factor: 1.5}
  # Flips: full turn, sampled landing distance.
  # The forward back flip (0.1 m) is infeasible at 2x and 4x for its seed, feasible at 8x (240000; docs/results.md).
  - {name: back_flip, family: back_flip, count: 2, distance: [-0.2, 0.1], budget_factor: 8}
  - {name: front_flip, family: front_flip, count: 2, distance: [0.1, 0.4], budget_factor: 2}
  - {name: left_flip, family: left_flip, count: 2, distance: [0.2, 0.5], budget_factor: 2}
  - {name: right_flip, family: right_flip, count: 2, distance: [-0.5, -0.2], budget_factor: 2}
  # Ground obstacles (paper IV-B: 5-35 cm), placed against the footprint as in full.yaml: a front jump's
  # front pair passes over it and the rear feet land short of it; Halton points over the sampled parameters.
  - name: front_jump_ground
    family: front_jump
    count: 4
    distance: [0.30, 0.37]
    ground_obstacle: {height: [0.05, 0.15], center: [0.25, 0.28], width: [0.03, 0.05]}
    budget_factor: 2
  - name: left_jump_ground
    family: left_jump
    count: 2
    distance: [0.22, 0.26]
    ground_obstacle: {height: [0.05, 0.15], center: 0.21, width: 0.04}
    budget_factor: 2
  - name: left_flip_ground
    family: left_flip
    count: 2
    distance: [0.55, 0.65]
    ground_obstacle: {height: [0.10, 0.30], center: 0.325, width: 0.05}
    budget_factor: 3
  # Aerial obstacle (a bar to pass under: occupies z >= height over its extent).
  - name: front_jump_aerial
    family: front_jump
    count: 2
    distance: [0.3, 0.55]
    aerial_obstacle: {height: [0.50, 0.70], center_fraction: 0.5, width: 0.20}
    budget_factor: 2
  # Window: a ground part `height` tall and an aerial part `opening` above it, same extent.
  - name: front_jump_window
    family: front_jump
    count: 2
    distance: [0.30, 0.37]
    window: {height: [0.05, 0.15], opening: 0.45, center: [0.25, 0.28], width: 0.04}
    budget_factor: 3
  # Desk: landing on a raised surface whose edge is edge_before_landing short of the landing point.
  - name: front_jump_desk
    family: front_jump
    count: 2
    distance: [0.52, 0.58]
    desk: {height: [0.10, 0.20], edge_before_landing: 0.25}   # the planner wants >= 0.25 m onto the desk
    budget_factor: 2

# The paper's showcase tasks (section V, Fig. 1, 7-9) with the planner's preset geometry
# (planner/include/jump_planner/presets.h).
tasks:
  # Each family's default task (what `sim_jump --family F` and `jump_cmd jump F` ask for without a distance or
  # rotation; common/src/jump_task.cpp), held exactly. The yaw spin's (pi) is yaw_spin_ccw_001 (3.142 rad, within
  # the selector's accuracy) and the back flip's (in place) showcase_back_flip.
  - {id: default_front_jump, family: front_jump, distance: 0.4, budget_factor: 2}
  - {id: default_rear_jump, family: rear_jump, distance: -0.3}
  - {id: default_left_jump, family: left_jump, distance: 0.3}
  - {id: default_right_jump, family: right_jump, distance: -0.3}
  - {id: default_front_flip, family: front_flip, distance: 0.0, rotation: 6.283185307179586, budget_factor: 2}
  - {id: default_left_flip, family: left_flip, distance: 0.3, rotation: -6.283185307179586, budget_factor: 2}
  - {id: default_right_flip, family: right_flip, distance: -0.3, rotation: 6.283185307179586, budget_factor: 2}
  - {id: showcase_back_flip, preset: back_flip, budget_factor: 2}
  - {id: showcase_left_flip_over_27cm, preset: left_flip_over_27cm, budget_factor: 4}
  - {id: showcase_window_30cm, preset: window_30cm, budget_factor: 4}
  - {id: showcase_desk_27cm, preset: desk_27cm, budget_factor: 4}
