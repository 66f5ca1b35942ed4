# Mini Cheetah robot model. Units SI, angles rad. Frames: body frame B at the CoM, x forward, y left, z up.
# Leg order (Cheetah-Software): 0 FR, 1 FL, 2 RR, 3 RL. Joints per leg: ab/ad (hip roll), hip pitch, knee.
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

# Multibody mass model, read by the planner (composite inertia in flight and stance), the MuJoCo model and
# the controller alike. Leg links from Cheetah-Software's Mini Cheetah CAD model (common/include/Dynamics/
# MiniCheetah.h there) for a LEFT leg, each in its own joint frame (origin at the joint, axes of B at zero
# joint angles; the ab/ad frame at the ab/ad joint, the thigh frame at the hip pitch joint, the shank frame at
# the knee). Right legs mirror y (com y and the xy, yz products change sign). inertia: [xx, yy, zz, xy, xz,
# yz] kg m^2 about the link's CoM. The 12 rotors' 0.055 kg each stay in the trunk (their inertia about the
# motor axis is the joints' armature, rotor_inertia below). One departure: the CAD thigh's zz of 408e-6 gives
# principal moments (408, 1791, 2295) 1e-6 kg m^2, which no rigid body has (408 + 1791 < 2295; MuJoCo refuses
# it); zz is raised to 505e-6, the least that satisfies the triangle inequality (it only turns the thigh about
# its own long axis).
leg_links:
  abad:  {mass: 0.54,  com: [0.0, 0.036, 0.0],   inertia: [381.0e-6, 560.0e-6, 444.0e-6, 58.0e-6, 0.45e-6, 0.95e-6]}
  thigh: {mass: 0.634, com: [0.0, 0.016, -0.02], inertia: [1983.0e-6, 2103.0e-6, 505.0e-6, 245.0e-6, 13.0e-6, 1.5e-6]}
  shank: {mass: 0.064, com: [0.0, 0.0, -0.061],  inertia: [245.0e-6, 248.0e-6, 6.0e-6, 0.0, 0.0, 0.0]}
# Trunk principal inertia about its CoM (at B), axes of B: Cheetah-Software's body inertia (11253, 36203,
# 42673) 1e-6 kg m^2 for its 3.3 kg body, scaled by mass to this trunk's 5.448 kg (the same distribution).
trunk_inertia: [0.018578, 0.059768, 0.070449]
trunk_size: [0.38, 0.196, 0.10]     # m, box dimensions (x, y, z) of the trunk collision geom, centred at B
rotor_inertia: 6.3e-5               # kg m^2 per rotor (Cheetah-Software rotorInertiaY); armature = I_r * N^2
joint_damping: 0.01                 # N m s/rad viscous friction per joint
