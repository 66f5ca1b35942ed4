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
restarts: 2                         # an infeasible search is planned again from up to 2 further seeds (docs/library.md)

groups:
  # Plain jumps (even grids over the distance) within the reach under the touchdown bounds (docs/library.md,
  # "Spec"): front <= 0.55 m, rear <= 0.6 m, sideways <= 0.42 m.
  - {name: front_jump, family: front_jump, count: 80, distance: [0.15, 0.55]}
  - {name: rear_jump, family: rear_jump, count: 40, distance: [-0.6, -0.15]}
  - {name: left_jump, family: left_jump, count: 50, distance: [0.15, 0.42]}
  - {name: right_jump, family: right_jump, count: 50, distance: [-0.42, -0.15]}
  # Yaw spin: yaw angle only, both directions, 45-270 deg.
  - {name: yaw_spin_ccw, family: yaw_spin, count: 40, rotation: [0.785, 4.712], budget_factor: 1.5}
  - {name: yaw_spin_cw, family: yaw_spin, count: 40, rotation: [-4.712, -0.785], budget_factor: 1.5}
  # Flips over the landing distance.
  - {name: back_flip, family: back_flip, count: 30, distance: [-0.4, 0.2], budget_factor: 2}
  - {name: front_flip, family: front_flip, count: 30, distance: [0.0, 0.5], budget_factor: 2}
  - {name: left_flip, family: left_flip, count: 30, distance: [0.1, 0.6], budget_factor: 2}
  - {name: right_flip, family: right_flip, count: 30, distance: [-0.6, -0.1], budget_factor: 2}
  # Ground obstacles (Halton points), placed against the footprint (front toe 0.20 m ahead of the CoM at
  # the start, knees 0.15 m behind their feet, outer toe 0.14 m to the side). Front jump: the front pair
  # passes over it and the rear feet land short of it, the trunk stands over it (heights to 15 cm: the
  # trunk's underside stands at 0.24 m, and -1.5 m/s at touchdown caps the apex; docs/library.md).
  - name: front_jump_ground
    family: front_jump
    count: 100
    distance: [0.30, 0.37]
    ground_obstacle: {height: [0.05, 0.15], center: [0.25, 0.28], width: [0.03, 0.05]}
    budget_factor: 1.5
  # Rear jump: the rear pair passes over it; it sits behind the rear knees (0.34 m behind the CoM).
  - name: rear_jump_ground
    family: rear_jump
    count: 50
    distance: [-0.38, -0.30]
    ground_obstacle: {height: [0.05, 0.12], center: -0.395, width: [0.03, 0.05]}
    budget_factor: 1.5
  # Sideways: the outer pair passes over it, the inner feet land short of it.
  - name: left_jump_ground
    family: left_jump
    count: 50
    distance: [0.20, 0.28]
    ground_obstacle: {height: [0.05, 0.15], center: 0.21, width: [0.03, 0.05]}
    budget_factor: 1.5
  - name: right_jump_ground
    family: right_jump
    count: 50
    distance: [-0.28, -0.20]
    ground_obstacle: {height: [0.05, 0.15], center: -0.21, width: [0.03, 0.05]}
    budget_factor: 1.5
  # Side flips over a wall (the paper's 27 cm showcase and its neighbours): the whole robot rolls over it. The
  # near face stays >= 0.30 m from the CoM: nearer, the pushing leg's hip-foot line crosses it (docs/planner.md).
  - name: left_flip_ground
    family: left_flip
    count: 40
    distance: [0.55, 0.65]
    ground_obstacle: {height: [0.10, 0.35], center: 0.325, width: 0.05}
    budget_factor: 2
  - name: right_flip_ground
    family: right_flip
    count: 40
    distance: [-0.65, -0.55]
    ground_obstacle: {height: [0.10, 0.35], center: -0.325, width: 0.05}
    budget_factor: 2
  # Aerial obstacles (bars to pass under).
  - name: front_jump_aerial
    family: front_jump
    count: 50
    distance: [0.25, 0.55]
    aerial_obstacle: {height: [0.45, 0.75], center_fraction: 0.5, width: [0.10, 0.30]}
    budget_factor: 1.5
  # Windows: ground part `height`, aerial part `opening` above it, placed like the ground obstacles.
  - name: front_jump_window
    family: front_jump
    count: 60
    distance: [0.30, 0.37]
    window: {height: [0.05, 0.15], opening: [0.40, 0.55], center: [0.25, 0.28], width: [0.03, 0.05]}
    budget_factor: 2
  # Desks 10-30 cm: the edge beyond the front toe, the rear feet land on the top.
  - name: front_jump_desk
    family: front_jump
    count: 60
    distance: [0.52, 0.58]
    desk: {height: [0.10, 0.30], edge_before_landing: [0.25, 0.27]}
    budget_factor: 2

tasks:
  - {id: showcase_back_flip, preset: back_flip, budget_factor: 2}
  - {id: showcase_left_flip_over_27cm, preset: left_flip_over_27cm, budget_factor: 3}
  - {id: showcase_window_30cm, preset: window_30cm, budget_factor: 3}
  - {id: showcase_desk_27cm, preset: desk_27cm, budget_factor: 3}
