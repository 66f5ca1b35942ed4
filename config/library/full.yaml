# Full pre-motion library, about 1000 tasks like the paper's (section IV-B): every family, ground obstacles
# 5-35 cm, aerial obstacles, windows, desks; yaw spin over the yaw angle only. Format: docs/library.md.
# Build it on a cluster with --shard K/N and `jump_planner merge` (docs/library.md has a Slurm example).
# Units SI, angles rad; distances and obstacle extents along the family's axis (x sagittal, y frontal).
format: jump_library_spec
version: 1
name: full
robot: robot/mini_cheetah.yaml
planner_config: planner/default.yaml
solver: lshade
budget: 60000                       # evaluations per task, times budget_factor and --budget-scale
seed: 20220725

groups:
  # Plain jumps (even grids over the distance).
  - {name: front_jump, family: front_jump, count: 60, distance: [0.2, 0.9]}
  - {name: rear_jump, family: rear_jump, count: 40, distance: [-0.6, -0.15]}
  - {name: left_jump, family: left_jump, count: 40, distance: [0.15, 0.6]}
  - {name: right_jump, family: right_jump, count: 40, distance: [-0.6, -0.15]}
  # Yaw spin: yaw angle only, both directions, 45-270 deg.
  - {name: yaw_spin_ccw, family: yaw_spin, count: 40, rotation: [0.785, 4.712], budget_factor: 1.5}
  - {name: yaw_spin_cw, family: yaw_spin, count: 40, rotation: [-4.712, -0.785], budget_factor: 1.5}
  # Flips over the landing distance.
  - {name: back_flip, family: back_flip, count: 30, distance: [-0.4, 0.2], budget_factor: 2}
  - {name: front_flip, family: front_flip, count: 30, distance: [0.0, 0.5], budget_factor: 2}
  - {name: left_flip, family: left_flip, count: 30, distance: [0.1, 0.6], budget_factor: 2}
  - {name: right_flip, family: right_flip, count: 30, distance: [-0.6, -0.1], budget_factor: 2}
  # Ground obstacles 5-35 cm between the take-off toes and the landing knees (Halton points).
  - name: front_jump_ground
    family: front_jump
    count: 150
    distance: [0.75, 1.0]
    ground_obstacle: {height: [0.05, 0.35], center_fraction: 0.42, width: [0.04, 0.12]}
    budget_factor: 2
  - name: rear_jump_ground
    family: rear_jump
    count: 60
    distance: [-0.9, -0.6]
    ground_obstacle: {height: [0.05, 0.25], center_fraction: 0.42, width: [0.04, 0.10]}
    budget_factor: 2
  - name: left_jump_ground
    family: left_jump
    count: 60
    distance: [0.45, 0.7]
    ground_obstacle: {height: [0.05, 0.30], center_fraction: 0.5, width: [0.04, 0.08]}
    budget_factor: 2
  - name: right_jump_ground
    family: right_jump
    count: 60
    distance: [-0.7, -0.45]
    ground_obstacle: {height: [0.05, 0.30], center_fraction: 0.5, width: [0.04, 0.08]}
    budget_factor: 2
  - name: left_flip_ground
    family: left_flip
    count: 50
    distance: [0.45, 0.7]
    ground_obstacle: {height: [0.05, 0.35], center_fraction: 0.5, width: [0.04, 0.08]}
    budget_factor: 3
  - name: right_flip_ground
    family: right_flip
    count: 50
    distance: [-0.7, -0.45]
    ground_obstacle: {height: [0.05, 0.35], center_fraction: 0.5, width: [0.04, 0.08]}
    budget_factor: 3
  # Aerial obstacles (bars to pass under).
  - name: front_jump_aerial
    family: front_jump
    count: 60
    distance: [0.4, 0.9]
    aerial_obstacle: {height: [0.45, 0.75], center_fraction: 0.5, width: [0.10, 0.30]}
    budget_factor: 2
  # Windows: ground part `height`, aerial part `opening` above it.
  - name: front_jump_window
    family: front_jump
    count: 80
    distance: [0.75, 1.0]
    window: {height: [0.05, 0.35], opening: [0.40, 0.55], center_fraction: 0.42, width: [0.04, 0.10]}
    budget_factor: 3
  # Desks 10-30 cm.
  - name: front_jump_desk
    family: front_jump
    count: 80
    distance: [0.45, 0.8]
    desk: {height: [0.10, 0.30], edge_before_landing: [0.28, 0.36]}   # the planner wants >= 0.25 m onto the desk
    budget_factor: 2

tasks:
  - {id: showcase_back_flip, preset: back_flip, budget_factor: 2}
  - {id: showcase_left_flip_over_27cm, preset: left_flip_over_27cm, budget_factor: 3}
  - {id: showcase_window_30cm, preset: window_30cm, budget_factor: 3}
  - {id: showcase_desk_27cm, preset: desk_27cm, budget_factor: 3}
