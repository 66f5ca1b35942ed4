# Cheetah-Software's own Mini Cheetah: the robot model of mit-biomimetics/Cheetah-Software,
# common/include/Dynamics/MiniCheetah.h (CAD inertias) and ActuatorModel.h (motor limits), for replaying its
# hardware-proven plans with its own laws (sim_reference, docs/simulation.md "Calibration on Cheetah-Software's
# hardware plans"). Units SI, angles rad. Frames: body frame B at the centre of the four ab/ad joints, x forward,
# y left, z up. Leg order FR, FL, RR, RL. Joints per leg: ab/ad, hip pitch, knee.
name: mini_cheetah_cheetah_software

# Whole robot: MiniCheetah.h's body 3.3 kg, per leg ab/ad link 0.54, thigh 0.634, shank 0.064 kg, and twelve
# rotors of 0.055 kg: 3.3 + 4 x 1.238 + 12 x 0.055 = 8.912 kg. As in mini_cheetah.yaml the rotors' mass rides in
# the trunk (3.96 kg) and their spin inertia is the joints' armature.
mass: 8.912

# MiniCheetah.h: _abadLinkLength 0.062, _hipLinkLength 0.209, _kneeLinkLength 0.195 (the file's current value; an
# older revision had 0.175; its 4 mm _kneeLinkY_offset is not modelled). The plans themselves were made on another
# geometry: their stance feet stay put (0.1 mm rms) only with hips at x = +-0.135 m and a 0.175 m shank, and drift
# 6-7 cm with this file's (docs/simulation.md, calibration). The replay plays the robot, so this file keeps
# MiniCheetah.h's robot.
abad_link_length: 0.062
thigh_link_length: 0.209
shank_link_length: 0.195
# _abadLocation = (bodyLength, bodyWidth, 0) / 2 = (0.19, 0.049, 0).
hip_offset: [0.19, 0.049, 0.0]
# Cheetah-Software's simulator touches the ground with a point at the shank tip; the real foot is a ~2 cm rubber
# ball, kept as the project's sphere (the robot stands 2 cm higher than a point foot would).
foot_radius: 0.02

# MiniCheetah.h has no joint limits. Ranges wide enough for every posture the laws command or the plans reach
# (mc_flip.dat: rear hip down to -2.11; front_jump_pitchup_v2.dat: rear hip -3.63, rear knee 2.61, the law's fold
# 2.5); knee within the hard stop (0.2) and the folded shank (2.8, RecoveryStand folds to 2.7-2.77).
joint_position_min: [-0.8, -4.0, 0.2]
joint_position_max: [0.8, 4.0, 2.8]
# ActuatorModel: the torque reaches zero where the back-EMF 2 kt N qd eats the 24 V: 40 rad/s (N 6), 25.7 rad/s (9.33).
joint_speed_max: [40.0, 40.0, 25.7]
# ActuatorModel's _motorTauMax 3 Nm at the motor times the gear ratio.
joint_torque_max: [18.0, 18.0, 27.99]
gear_ratio: [6.0, 6.0, 9.33]

friction_coefficient: 0.7
gravity: 9.81

# FSM_State_RecoveryStand's stand.
stand_joint_angles: [0.0, -0.8, 1.6]

# Leg links exactly as mini_cheetah.yaml (MiniCheetah.h's CAD links; the thigh's zz raised to 505e-6 there for
# the triangle inequality).
leg_links:
  abad:  {mass: 0.54,  com: [0.0, 0.036, 0.0],   inertia: [381.0e-6, 560.0e-6, 444.0e-6, 58.0e-6, 0.45e-6, 0.95e-6]}
  thigh: {mass: 0.634, com: [0.0, 0.016, -0.02], inertia: [1983.0e-6, 2103.0e-6, 505.0e-6, 245.0e-6, 13.0e-6, 1.5e-6]}
  shank: {mass: 0.064, com: [0.0, 0.0, -0.061],  inertia: [245.0e-6, 248.0e-6, 6.0e-6, 0.0, 0.0, 0.0]}
# About B: MiniCheetah.h's body inertia (11253, 36203, 42673) 1e-6 kg m^2 plus its twelve 0.055 kg rotors as
# points where MiniCheetah.h puts them at zero joint angles (ab/ad rotors (+-0.125, +-0.049, 0), hip rotors
# (+-0.19, +-0.089, 0), knee rotors (+-0.19, +-0.111, 0) m) with their 33e-6 kg m^2 across the spin axis (the spin
# itself is the joints' armature): the rotors sit at the hips, so they add 0.019 kg m^2 in pitch.
trunk_inertia: [0.016498, 0.055657, 0.067372]
trunk_size: [0.38, 0.196, 0.10]   # the project's trunk shell (MiniCheetah.h's 0.38 x 0.098 x 0.10 spans the hips only)
rotor_inertia: 6.3e-5             # MiniCheetah.h rotor 63e-6 kg m^2 about its spin axis; armature I_r N^2
joint_damping: 0.01               # MiniCheetah.h _jointDamping (its 0.2 Nm dry friction is not modelled)
