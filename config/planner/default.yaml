# Jump planner configuration (docs/formulation.md). Units SI, angles rad, times s. Read once, validated.

fitness:
  mode: priority            # priority (paper Eq. 13 / Algorithm 2) | flat_penalty | feasibility_rules
  beta: 1000.0              # paper III-D
  # Constraint groups, LOWEST priority first (k_ij = i * max_j + j grows along this list), our validity group
  # (solver residual, leg reach, absurd speeds) on top and our leg_clearance group (legs apart) next to the
  # obstacle group. The paper's order (with ours added) is
  #   [contact_force, friction_cone, joint_angle, joint_speed, joint_torque, joint_height, obstacle, leg_clearance,
  #    validity];
  # the default reverses it: contact and friction weigh most (docs/solver-comparison.md compares the two).
  tiers: [obstacle, leg_clearance, joint_height, joint_torque, joint_speed, joint_angle, friction_cone, contact_force, validity]
  # Weights of the groups in flat_penalty mode (same names as tiers).
  flat_weights: {contact_force: 1, friction_cone: 1, joint_angle: 1, joint_speed: 1, joint_torque: 1,
                 joint_height: 1, obstacle: 1, leg_clearance: 1, validity: 10}

margins:
  mu_plan: 0.5              # friction planned below the real mu 0.7 (docs/simulation.md, "Contact model")
  f_zmin: 1.0               # N, paper III-C
  f_zmin_fade: 0.015        # s before a planned lift-off in which the minimum force fades linearly to 0
  torque_fraction: 0.8      # plan at most this fraction of joint_torque_max (PD headroom)
  speed_fraction: 0.9       # plan at most this fraction of joint_speed_max
  z_min: 0.05               # m, non-foot joints and the trunk above the local surface (paper III-C)
  obstacle_margin: 0.03     # m, every obstacle enlarged by this (paper Fig. 5)
  # Leg-leg clearance: the judge's collision geoms (config/sim/mujoco.yaml robot.thigh_radius, shank_radius; the
  # foot sphere is the robot's foot_radius) of legs that can meet stay this far apart (docs/formulation.md).
  leg_clearance: 0.015      # m
  thigh_radius: 0.015       # m, capsule hip pitch joint - knee
  shank_radius: 0.010       # m, capsule knee - foot sphere
  max_body_speed: 6.0       # m/s, validity: beyond this a plan is absurd
  max_body_rate: 25.0       # rad/s, validity
  absurd_joint_speed_factor: 2.5   # validity: joint speed beyond this times the limit
  max_force_rate: 25000.0   # N/s per planar leg; a faster force change counts as a contact-force violation

sampling:
  stance_dt: 0.010          # s, constraint grid during the optimisation (stance)
  flight_dt: 0.012          # s, constraint grid in flight (obstacles are checked swept between samples)
  flight_rotation_intervals: 12   # Simpson intervals of the flight rotation integral (even; x4 on the final grid)
  coarse_tightening: 0.03   # limits tightened by this fraction on the coarse grid (peaks between samples)
  final_dt: 0.001           # s, the final answer is re-checked and re-simulated on this grid
  frame_rate_hz: 200.0      # trajectory frames

# Stance rotation model. The stance phases turn the trunk as a rigid body with a constant inertia about the
# plane normal. frontal_roll_inertia: effective = for the frontal families the inertia the multibody robot shows
# while its stance feet stay planted (planted legs do not roll with the trunk; Table I's Ixx 0.070 is mostly
# legs): at the stand 0.027 with four feet, 0.048 with one side planted; rigid_body = Table I's Ixx (the
# planned GRFs then carry ~1.4x the angular momentum of the planned joint motion: side flips over-rotate in
# MuJoCo). Yaw stances and sagittal jumps use Table I.
# sagittal_pitch_inertia per sagittal family (phase 2: one pair planted, the trunk pivots freely about its feet):
# multibody = the trunk turns as the multibody robot does under the planned joint motion (effective inertia
# with the planted pair, 0.20-0.23 on back flips, GRF moment about the whole-robot CoM; docs/formulation.md
# "stance rotation"); rigid_body = Table I's Iyy about B. Chosen per family by the MuJoCo landings: with rigid_body
# the back flip's trunk pitches ahead of the plan and lands short, and the rear jump's front pair pushes 12 %
# harder backward than planned (friction ratio 0.54 where the plan has 0.47: it slides below mu 0.52); front
# flips land as planned with rigid_body and pitch ahead with multibody (unexplained). Front jumps: multibody lands
# the 27 cm desk, rigid_body the aerial obstacles (docs/formulation.md); rigid_body is shipped.
stance:
  frontal_roll_inertia: effective
  sagittal_pitch_inertia: {front_jump: rigid_body, rear_jump: multibody, back_flip: multibody, front_flip: rigid_body}

# Flight posture schedule per planar leg (q = ab/ad, hip, knee of the representative leg; ab/ad of a left leg).
swing:
  tuck_ramp: 0.09           # s, from the lift-off posture (and joint speed) into the tuck
  untuck_lead: 0.15         # s before the planned touchdown the untuck starts
  untuck_ramp: 0.09         # s, tuck -> landing posture
  landing_hip_forward: 0.25 # rad added to the stand hip toward the direction of travel (feet ahead of hips)
  landing_knee: 1.25        # rad, straighter than the stand 1.6
  landing_abad_outward: 0.15 # rad, frontal families: feet toward the travel direction
  # Yaw spin: the touchdown yaw is aimed short of the target by the yaw the robot turns on past the planned
  # touchdown yaw in MuJoCo with the landing controller, by the plan's touchdown yaw rate: [rate rad/s,
  # overshoot rad] knots, linear between them (0 at rate 0; past the last knot along the last segment).
  # Measured on spins of 45-270 deg planned with no aim-short (seeds 1-2) and judged by config/sim/mujoco.yaml
  # (docs/planner.md "Yaw spin touchdown"). [] = touch down at the target yaw.
  spin_overshoot: [[4.3, 0.10], [6.2, 0.29], [6.7, 0.32], [8.2, 0.47], [9.4, 0.50], [11.6, 0.71], [12.9, 0.99]]
  # Full tuck (tuck depth 1) for flips and jumps: front legs, rear legs (sagittal); frontal uses `side`.
  tuck_front: [0.0, -1.2, 2.6]
  tuck_rear: [0.0, 0.4, 2.6]
  tuck_side: [0.0, -0.6, 2.6]

# Obstacle tasks (ground or aerial obstacles, or a raised landing surface) of the sagittal families: the
# design vector gets five more variables after the 18 (docs/formulation.md, "obstacle swing"):
#   [tuck depth of the rear pair (`tuck` is then the front pair's), full-tuck hip angle of the front pair,
#    of the rear pair, untuck lead of the front pair, of the rear pair]
# so each pair can fold out of the way of an edge and unfold onto the far side when it is clear.
obstacle_swing:
  enabled: true
  tuck_hip: [[-1.6, -0.4], [-1.4, 1.5]]   # rad, front pair, rear pair (the tuck knee stays the configured 2.6)
  untuck_lead: [[0.06, 0.35]]             # s before the planned touchdown the untuck starts (ramp <= lead)
  budget_factor: 2.0                      # default budget x this for obstacle tasks of the planar families
  bounds: {jump: jump_obstacle}           # obstacle tasks of a family with bounds `jump` use `jump_obstacle`
  landing_hip_forward: 0.45               # rad, replaces swing.landing_hip_forward for obstacle jumps (not flips):
                                          # the feet land further ahead, the touchdown is aimed shorter by the lead
  # Jumps OVER obstacles (a ground obstacle beyond the leading toes at the start and short of the trailing
  # feet standing at the target, e.g. the window's wall; front jumps only, not a desk, not flips): the whole
  # robot passes it. The full-tuck hip angle is used as it is (the tuck depth folds only the
  # knee: a pair can swing forward with the knee straight or folded), the untuck ramps over its whole lead
  # (a slow unfold of the knees within the joint speed limit), and the landing posture and bounds below.
  over:
    landing_hip_forward: 0.45
    landing_knee: 1.25
    untuck_lead: [[0.06, 0.35]]
    # Full-tuck hip bounds: front feet fold up behind the front hips, rear legs fold forward under the trunk
    # (with the obstacle_swing.tuck_hip ranges DE settles on rear legs trailing backwards, which sweep down
    # through the obstacle when they unfold).
    tuck_hip: [[-1.6, -1.0], [0.3, 1.5]]
    # Tuck ramps long enough for the joint speed limits; the hip's this many times the knee's (knee first:
    # a lifted foot rises before it travels).
    tuck_hip_ramp_factor: 1.6
    bounds: {jump: jump_over}
  # Front jumps whose ground obstacle lies between the rear and front stand feet at the target (the front pair
  # lands beyond it, the rear pair short of it; not a desk, not flips; rear jumps keep landing_hip_forward): the
  # feet land less far ahead of the hips, so B touches down nearer its stand over the landed feet. With 0.45 B
  # touches down behind that stand, the legs stop its forward motion and the front thighs meet the obstacle while
  # it settles (docs/planner.md, "Straddled ground obstacles"). Absent = off.
  straddle:
    landing_hip_forward: 0.25

# Obstacle tasks of the frontal families (left/right jumps and flips with ground obstacles; optional section).
# Their budget is the obstacle tasks' (obstacle_swing.budget_factor), and on the coarse grid their obstacles grow
# by 0.1 x sampling.coarse_tightening m as the heights do (docs/formulation.md, "Constraint groups", grids).
frontal_obstacle:
  stance_dt: 0.005          # s, optimiser's stance grid (at 10 ms the pushing leg's ab/ad torque and links peak
                            # between samples, and coarse-feasible plans fail the 1 ms check)

# Families: which planar leg pushes last (phase 2) and the design bounds set.
# Planar legs: 0 = front (sagittal) or right (frontal) pair, 3 = rear or left pair.
# long_bounds (optional): plain tasks (no obstacle, no desk) landing more than `beyond` m along the axis use the
# class `bounds` instead. `jump` plans front jumps up to 0.55 m and `jump_long` from 0.5 m on, so the switch lies
# where both plan (docs/planner.md, "Long jumps").
families:
  front_jump: {push_last: rear, bounds: jump, long_bounds: {beyond: 0.55, bounds: jump_long}}
  rear_jump: {push_last: front, bounds: jump}
  left_jump: {push_last: right, bounds: side_jump}
  right_jump: {push_last: left, bounds: side_jump}
  back_flip: {push_last: rear, bounds: flip}
  front_flip: {push_last: front, bounds: flip}
  left_flip: {push_last: left, bounds: side_flip}
  right_flip: {push_last: right, bounds: side_flip}
  yaw_spin: {push_last: all, bounds: yaw}

# Design bounds [lower, upper] in the family's canonical orientation: u and theta (and their rates) are
# multiplied by the family's mirror sign (+1 front_jump, left_jump, back_flip, left_flip, yaw_spin; -1 the
# mirrored ones), so "forward" is positive. dz1 is relative to the stand height. Planar design vector:
# [d1, d2, d3, u1, dz1, th1, du1, dz1dot, dth1, du3, dz3, dth3, tuck, a1u, a1z, a2u, a2z, a1th]: the last
# five scale unit-peak GRF shapes (m/s^2 of force per mass; rad/s^2 for the phase-1 moment) that change no
# boundary state (docs/formulation.md).
# Yaw: [d1, d2, d3, dz1, psi1, dz1dot, dpsi1, dz3, dpsi3, tuck].
bounds:
  jump:
    d: [[0.12, 0.45], [0.06, 0.35], [0.12, 0.6]]
    s1: [[-0.05, 0.15], [-0.10, 0.06], [-0.5, 0.5], [-0.5, 2.0], [-0.8, 1.5], [-6.0, 6.0]]
    touchdown: [[0.0, 1.2], [-1.5, -0.1], [-3.0, 3.0]]
    tuck: [0.0, 1.0]
    shape: [-6.0, 6.0]
    shape_rotation: [-60.0, 60.0]
  # Jumps over obstacles and onto a desk: longer stance, more pitch in stance (the nose lifts over an edge).
  jump_obstacle:
    d: [[0.12, 0.50], [0.06, 0.40], [0.12, 0.6]]
    s1: [[-0.10, 0.15], [-0.12, 0.08], [-0.9, 0.5], [-0.8, 2.0], [-0.8, 2.0], [-10.0, 6.0]]
    touchdown: [[0.0, 1.2], [-1.5, -0.1], [-3.0, 3.0]]
    tuck: [0.0, 1.0]
    shape: [-6.0, 6.0]
    shape_rotation: [-60.0, 60.0]
  # Jumps over obstacles (obstacle_swing.over): touchdown up to 1.6 m/s forward and 2.0 m/s down.
  jump_over:
    d: [[0.12, 0.50], [0.06, 0.40], [0.12, 0.6]]
    s1: [[-0.10, 0.15], [-0.12, 0.08], [-0.9, 0.5], [-0.8, 2.0], [-0.8, 2.0], [-10.0, 6.0]]
    touchdown: [[0.0, 1.6], [-2.0, -0.1], [-3.0, 3.0]]
    tuck: [0.0, 1.0]
    shape: [-6.0, 6.0]
    shape_rotation: [-60.0, 60.0]
  # Plain front jumps beyond 0.55 m (families.front_jump.long_bounds): from a lift-off the rear legs reach, their
  # flight needs more than `jump`'s touchdown bounds allow (0.8 m: 0.36 s, touching down at 1.6 m/s forward and
  # 2.0 m/s down). The bounds of `jump_over` (its 0.85 m jumps land in MuJoCo) with the CoM kept from moving back
  # in phase 1 (u1 >= 0; down to -0.10 no seed of 1-3 plans 0.8 m). docs/planner.md, "Long jumps".
  jump_long:
    d: [[0.12, 0.50], [0.06, 0.40], [0.12, 0.6]]
    s1: [[0.0, 0.15], [-0.12, 0.08], [-0.9, 0.5], [-0.8, 2.0], [-0.8, 2.0], [-10.0, 6.0]]
    touchdown: [[0.0, 1.6], [-2.0, -0.1], [-3.0, 3.0]]
    tuck: [0.0, 1.0]
    shape: [-6.0, 6.0]
    shape_rotation: [-60.0, 60.0]
  side_jump:
    d: [[0.12, 0.45], [0.06, 0.35], [0.12, 0.6]]
    s1: [[-0.05, 0.12], [-0.10, 0.06], [-0.5, 0.5], [-0.5, 1.5], [-0.8, 1.5], [-6.0, 6.0]]
    touchdown: [[0.0, 1.0], [-1.5, -0.1], [-3.0, 3.0]]
    tuck: [0.0, 1.0]
    shape: [-6.0, 6.0]
    shape_rotation: [-60.0, 60.0]
  flip:
    d: [[0.12, 0.45], [0.08, 0.40], [0.30, 0.75]]
    s1: [[-0.10, 0.10], [-0.10, 0.08], [-1.2, 0.3], [-1.0, 1.0], [-0.8, 2.0], [-12.0, 3.0]]
    touchdown: [[-1.0, 1.0], [-2.8, -0.1], [-12.0, -1.0]]
    tuck: [0.0, 1.0]
    shape: [-6.0, 6.0]
    shape_rotation: [-60.0, 60.0]
  side_flip:
    d: [[0.12, 0.45], [0.08, 0.40], [0.30, 0.75]]
    s1: [[-0.10, 0.15], [-0.10, 0.08], [-1.2, 0.3], [-1.0, 1.5], [-0.8, 2.0], [-14.0, 3.0]]
    touchdown: [[-1.0, 1.0], [-2.8, -0.1], [-14.0, -1.0]]
    tuck: [0.0, 1.0]
    shape: [-6.0, 6.0]
    shape_rotation: [-60.0, 60.0]
  yaw:
    d: [[0.12, 0.45], [0.06, 0.35], [0.15, 0.6]]
    # [dz1, psi1, dz1dot, dpsi1]
    s1: [[-0.10, 0.06], [-0.6, 0.8], [-0.8, 1.5], [-4.0, 12.0]]
    # [dz3, dpsi3]
    touchdown: [[-1.5, -0.1], [0.0, 12.0]]
    tuck: [0.0, 1.0]

solver:
  default: lshade
  budget: 60000             # evaluations
  population: 0             # 0 = the solver's own rule (L-SHADE 18 D, DE/SaDE 10 D)
  stagnation: 0             # evaluations without improvement before stopping (0 = off)

# Warm-started plans (`jump_planner plan --warm-start LIBDIR`; docs/library.md "Warm start"): a small population
# around the designs of the library's entries nearest the task, the interpolant of the two nearest first.
# Optional section (without it: 8 designs, the solver's population, half of it within 5 % of them).
warm_start:
  count: 3                  # nearest entries whose designs seed it (--warm-start-count overrides)
  population: 8             # initial population (0 = the solver's rule)
  seeded_fraction: 1.0      # part of it seeded from the designs (the rest uniform random)
  spread: [0.001, 0.02]     # scatter radius about a design, fraction of each bound range: log-uniform in this range
  budget: 15000             # evaluations when no --budget is given (0 = solver.budget)
  patience: 3000            # nothing feasible after this many evaluations: the rest plans cold (0 = off); without
                            # --budget the cold run gets solver.budget's rest
