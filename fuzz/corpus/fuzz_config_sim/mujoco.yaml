# MuJoCo 2.2 simulation of the Mini Cheetah (sim/, docs/simulation.md). SI units.
# The robot itself (masses, links, limits, rotor inertia) comes from config/robot/mini_cheetah.yaml.

timestep: 0.0005            # s, physics step; the joint PD law runs at this rate (as motor drivers do)
integrator: euler           # euler | implicit

contact:
  # Friction cone. MuJoCo's default pyramidal cone lets feet creep under hard pushes near mu
  # (docs/simulation.md, contact model); an elliptic cone with a high impratio holds them. Measured in docs/simulation.md.
  cone: elliptic            # elliptic | pyramidal
  impratio: 10              # ratio of frictional to normal constraint impedance (1 = MuJoCo default)
  friction: 0.7             # sliding mu of ground, obstacles and feet (robot YAML: 0.7)
  condim: 3                 # 3 = sliding friction only
  solref: [0.005, 1.0]      # contact time constant (s) and damping ratio; stiffer than MuJoCo's 0.02
  solimp: [0.9, 0.95, 0.001]

robot:
  ground_clearance: 0.0005  # m, feet start this far above the ground
  thigh_radius: 0.015       # m, capsule radius of a thigh collision geom
  shank_radius: 0.010       # m, capsule radius of a shank collision geom (the foot sphere is separate)
  # Robot geoms collide with each other too (each thigh with the trunk excepted: it starts inside the box); a
  # self contact fails a run like any non-foot contact.
  self_collision: true
  # Motor voltage limit (Cheetah-Software ActuatorModel): joint torque within gear 1.5 kt (+-V - 2 kt gear qd) / R
  # and +-joint_torque_max (robot YAML gear ratios): the hip keeps 24 Nm to 24 rad/s along the motion, the knee
  # (9.33) to 19 rad/s; braking gets more. false = constant +-joint_torque_max at any speed.
  torque_speed_limit: true
  actuator: {battery_voltage: 24.0, motor_kt: 0.05, motor_resistance: 0.173}   # Cheetah-Software MiniCheetah

# Optional: white Gaussian noise on what the controller reads (0 = exact; without the section, exact). Levels of
# the Mini Cheetah's sensors (docs/simulation.md "Sensor noise"): rotor-side 14-bit magnetic encoder (+-0.2 deg
# dynamic error, taken as 0.1 deg rms) through the 6:1 gearbox; the drivers' filtered encoder-differenced speed;
# the LORD MicroStrain 3DM-GX5-25 gyro (0.005 deg/s/sqrt(Hz)) read at 1 kHz.
sensor_noise:
  joint_position: 0.0003    # rad, std of each joint angle
  joint_velocity: 0.1       # rad/s, std of each joint speed
  gyro: 0.003               # rad/s, std of each gyro axis (B)
  seed: 1

# s, from the controller's write to the motors applying it (one 1 kHz control tick: the CAN transfer and the
# drivers' own cycle). Applied at physics-step resolution (0.5 ms); at most 0.01 s.
command_latency: 0.001

# Ranges of the randomized certification (sim_jump --certify --robust N): each rollout draws every value
# uniformly from its range, as a function of (seed, entry id, rollout index); the sensor noise above stays on.
randomization:
  friction: [0.45, 0.9]             # sliding mu of every contact
  trunk_mass_fraction: 0.10         # trunk mass and inertia x (1 +- this)
  com_offset: 0.015                 # m, trunk CoM moved by +- this along each axis of B
  torque_constant_fraction: 0.10    # per joint: torque made = commanded x (1 +- this)
  command_latency: [0.0, 0.002]     # s
  landing_height: 0.01              # m, landing surface +- this relative to the take-off surface
  stance_offset: 0.01               # m, each start foot moved by +- this along x and y of B

# What the controller is told beyond joints and IMU: B's position and velocity in W, as motion capture would
# (true), or nothing, as on the CAN robot without it (false: the obstacle jumps' flight clock falls back to leg
# odometry, the landing starts from the planned touchdown velocity, the stand has no height correction).
body_state_to_controller: false

scene:
  obstacle_width: 2.0       # m, extent of a box across the family's axis
  aerial_thickness: 0.3     # m, vertical size of an aerial box above its lower edge
  desk_length: 2.0          # m, length of a desk along the family's axis
