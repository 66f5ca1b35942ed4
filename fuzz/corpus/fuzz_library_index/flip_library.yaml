# The CAN flips suite's library (tests/can/suite_flips.sh): the stored planner output of tests/sim/data as two
# entries, copied next to this index in the guest. Tasks are the showcase presets (common/src/showcase_tasks.cpp);
# no certification record: the suite plays them with jump_ctrl --allow-uncertified on both back ends.
format: jump_library_index
version: 1
robot: mini_cheetah
entries:
  - id: back_flip
    family: back_flip
    file: back_flip.traj
    feasible: true
    violated: []
    task: {distance: 0, rotation: -6.283185307179586, landing_height: 0, landing_surface_start: 0}
    pos_d: [0, 0, 0.306]
    rpy_d: [0, -6.283185307179586, 0]
    optimal_energy_cost: 0
    optimal_design: []
    optimal_3phase_time: [0, 0, 0]
  - id: window_30cm
    family: front_jump
    file: window_30cm.traj
    feasible: true
    violated: []
    task:
      distance: 0.8
      rotation: 0
      landing_height: 0
      landing_surface_start: 0
      obstacles:
        - {kind: ground, start: 0.28, end: 0.33, height: 0.30}
        - {kind: aerial, start: 0.28, end: 0.33, height: 0.75}
    pos_d: [0.8, 0, 0.306]
    rpy_d: [0, 0, 0]
    optimal_energy_cost: 0
    optimal_design: []
    optimal_3phase_time: [0, 0, 0]
