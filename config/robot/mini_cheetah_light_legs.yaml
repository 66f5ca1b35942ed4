# A LENIENT Mini Cheetah for comparing judges only (docs/results.md). Units SI, angles rad. Frames: body frame B,
# x forward, y left, z up. Leg order 0 FR, 1 FL, 2 RR, 3 RL; joints ab/ad, hip pitch, knee.
name: mini_cheetah

# Whole robot, paper Table I. The trunk carries what the four legs leave (10.4 - 4 x 1.238 = 5.448 kg); the
# whole-robot inertia is not read: it follows from the links below (docs/robot-model.md compares it with
# Table I's lumped (0.07, 0.26, 0.242) kg m^2).
mass: 10.4                          # kg

# Leg geometry, paper Table I (ab/ad link L0, thigh L1, shank L2).
abad_link_length: 0.072             # m
thigh_link_length: 0.211            # m
shank_link_length: 0.200            # m
# Ab/ad joint positions from the CoM in B, Cheetah-Software MiniCheetah.h (+-bodyLength/2, +-bodyWidth/2).
hip_offset: [0.19, 0.049, 0.0]      # m; signs per leg: x + front / - rear, y + left / - right
foot_radius: 0.02                   # m, sphere at the shank tip

# Joint limits per joint type [ab/ad, hip, knee]. The paper gives none; chosen from the leg geometry:
# ab/ad: beyond +-0.8 rad the thigh meets the trunk side;
# hip: -2.0 rad points the thigh about 25 deg above forward horizontal (tucked flip), +1.6 rad the thigh
# backward near horizontal before the knee meets the trunk; knee: 0.3 rad is short of full extension (the
# knee's hard stop), 2.75 rad folds the shank against the thigh.
joint_position_min: [-0.8, -2.0, 0.3]   # rad
joint_position_max: [0.8, 1.6, 2.75]    # rad
# Speed limits: Cheetah-Software ActuatorModel, hip torque falls to 0 at 40 rad/s, knee (belt 9.33/6) ~26 rad/s.
joint_speed_max: [40.0, 40.0, 26.0]     # rad/s
# Paper IV-A: max joint torque extended from 18 to 24 Nm.
joint_torque_max: [24.0, 24.0, 24.0]    # Nm at the joint
gear_ratio: [6.0, 6.0, 9.33]            # Cheetah-Software

# Environment.
friction_coefficient: 0.7           # mu, paper III-C (real ground); the planner plans with a margin below it
gravity: 9.81                       # m/s^2

# Nominal stand (joint angles per joint type; ab/ad sign mirrored per side by the model).
stand_joint_angles: [0.0, -0.8, 1.6]    # rad

# A LENIENT robot for comparing judges (docs/results.md), not the Mini Cheetah: 0.60 kg legs, the ab/ad mass a
# point at the hip pitch joint, thigh and shank uniform rods, the trunk carrying 8.0 kg. Everything else is
# mini_cheetah.yaml's.
leg_links:
  abad:  {mass: 0.25, com: [0.0, 0.072, 0.0],   inertia: [1.0e-7, 1.0e-7, 1.0e-7, 0.0, 0.0, 0.0]}
  thigh: {mass: 0.28, com: [0.0, 0.0, -0.1055], inertia: [1.038823e-03, 1.038823e-03, 1.0e-7, 0.0, 0.0, 0.0]}
  shank: {mass: 0.07, com: [0.0, 0.0, -0.1],    inertia: [2.333333e-04, 2.333333e-04, 1.0e-7, 0.0, 0.0, 0.0]}
# The trunk inertia that gives the stand Table I's pitch and roll (0.07, 0.26) with these legs.
trunk_inertia: [0.015, 0.144, 0.1295]
trunk_size: [0.38, 0.196, 0.10]     # m, box dimensions (x, y, z) of the trunk collision geom, centred at B
rotor_inertia: 6.3e-5               # kg m^2 per rotor (Cheetah-Software rotorInertiaY); armature = I_r * N^2
joint_damping: 0.01                 # N m s/rad viscous friction per joint
