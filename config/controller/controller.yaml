# Jump controller parameters (fsm_states/, docs/controller.md). Units SI, angles rad, durations s.
# Gains are per joint type [ab/ad, hip, knee] and apply to every leg.

control_rate_hz: 1000            # 1 kHz (paper IV-C); 500 works the same: nothing here counts ticks

# Passive / Damping (e-stop): kp = 0, tau_ff = 0, this joint damping.
damping_kd: 1.0                  # Nm s/rad

# StandUp: smooth ramp from the current joints to the stand.
stand_up_duration: 1.0           # s
stand_up_gains: {kp: [80, 80, 80], kd: [1.5, 1.5, 1.5]}
# BalanceStand: joint PD to the stand (feet placed by IK) with a small attitude / height correction.
stand_gains: {kp: [100, 100, 100], kd: [2.0, 2.0, 2.0]}
stand_height_gain: 0.5           # m foot shift per m CoM height error (used when the back end knows the height)
stand_attitude_gain: 0.5         # fraction of the roll/pitch error the feet correct

# Standing check: gate for accepting a jump and for handing a landed jump back to BalanceStand.
standing_max_joint_error: 0.15   # rad, |q - q_stand|
standing_max_joint_speed: 1.0    # rad/s, of the joint speeds low-passed with the time constant below
joint_speed_filter_time_constant: 0.02  # s (0: raw); noisy encoder speeds on 12 joints never all pass a raw check
standing_max_tilt: 0.15          # rad, roll and pitch
standing_min_time: 0.2           # s in BalanceStand before a jump is accepted

# Jump state (FSM_State_Jump).
blend_duration: 0.3              # s, stand -> first trajectory frame
# Stiff stance gains track the planned push (docs/controller.md, "Gains and timings").
jump_stance_gains: {kp: [100, 100, 100], kd: [2.5, 2.5, 2.5]}
# Planted legs' joints from the IK of the planned body pose to the feet measured at the jump's start (a robot
# set down off the plan's footprint pushes off with the planned body path); the correction fades with this
# time constant after each foot's planned lift-off.
stance_from_measured_feet: true
stance_offset_release_time: 0.05  # s
# Trunk feedback during the push (docs/controller.md, "Trunk feedback in the push"): a wrench on the trunk
# dF = m (kp e_p + kv e_v), dM = I (kR e_R + kw e_w) from the IMU and the planted legs' odometry, shared by the
# planted feet (least squares), bounded per foot, added to their feed-forward. All gains 0 = off.
stance_feedback:
  position_gain: 50.0   # 1/s^2
  velocity_gain: 10.0   # 1/s
  attitude_gain: 100.0  # 1/s^2
  rate_gain: 20.0       # 1/s
  max_foot_force: 40.0  # N per foot
flight_gains: {kp: [60, 60, 60], kd: [1.5, 1.5, 1.5]}
# Paper IV-C landing gains kp diag(25,45,45), kd diag(1.5,2.5,2.5); landing_gains_scale multiplies both. Hip kd
# 1.65, not 2.5: x3 = 4.95 is within the hip motor's KD_MAX 5 (the firmware would clamp 7.5 to 5).
landing_gains: {kp: [25, 45, 45], kd: [1.5, 1.65, 2.5]}
landing_gains_scale: 3.0
# The configured tuck (task profiles without use_plan_flight, below; for plans without a tuck: it changes the
# flight inertia the plan's rotation assumes).
tuck_ramp_duration: 0.08         # s, take-off posture -> tuck
tuck_front_q: [0.0, -1.2, 2.6]   # rad, front legs (ab/ad as for a left leg)
tuck_rear_q: [0.0, 0.4, 2.6]     # rad, rear legs
untuck_lead_time: 0.15           # s before the planned touchdown
untuck_duration: 0.08            # s, tuck -> landing posture
# Height and vertical speed for the measured-fall flight clock (task profiles, below): the back end's body
# position if it has one, else leg odometry (B's height and velocity from the planted legs at take-off,
# propagated ballistically); true: odometry always.
flight_clock_from_leg_odometry_only: false
# s: the odometry's take-off height and vertical speed are the plan's plus a line fitted through the
# measured-minus-planned residuals over the push's last leg_odometry_fit_window (one raw J(q) qd sample carries
# the encoders' velocity noise into the whole flight); 0: the last raw sample. At most 127 control periods.
leg_odometry_fit_window: 0.03
# Landing posture: feet ahead of the hips in the direction of travel, knees straighter than the stand, the
# whole posture re-expressed through the measured attitude so the legs reach along gravity.
landing_front_hip_offset: 0.3    # rad added to the stand hip angle of the front legs (+: foot forward)
landing_rear_hip_offset: -0.2    # rad, rear legs
landing_knee: 1.2                # rad (stand 1.6)
landing_capture_gain: 1.0        # feet shifted so the footprint reaches the capture point v sqrt(h/g) along the
                                 # travel (x sqrt(h/g); 0 = off): sideways mostly, the stance is narrow
landing_capture_reach_factor: 1.6 # the footprint's reach (feet around the CoM) counts this much (compliance);
                                   # in MuJoCo a smaller factor over-shifts the feet: the 0.4 m front jump vaults
landing_velocity_gain: 0.06       # m extra foot shift per m/s of horizontal velocity (measured, else planned);
                                 # less lets a 1.5 m/s front-jump landing vault (MuJoCo)
landing_max_foot_shift: 0.12     # m
landing_obstacle_clearance: 0.04 # m beyond the foot radius: a shifted foot stops this far short of the face of a
                                 # ground obstacle it was planned beside (the plan checked its own feet, not the shift)
landing_max_attitude_compensation: 0.7  # rad, largest tilt the posture is rotated for
# Feet at the stand footprint for the landing (under the hips, landing_foot_extension lower), instead of the
# three numbers above: the stand after the landing keeps that footprint, so no foot slides to reach it.
landing_feet_at_stand_footprint: true
landing_foot_extension: 0.04     # m below the stand's foot height: the stroke that absorbs the impact
# Task profiles: what a task's class changes in the flight and the landing (docs/controller.md, "Task classes").
# A task belongs to the first class it fits, in this order ("desk": landing height > 0; "bar": an aerial
# obstacle; classifyTask in fsm_states/include/jump_fsm/task_profile.h):
#   flip_onto_desk           a flip onto a desk
#   flip_over_obstacle       a flip over a ground obstacle (a bar allowed)
#   flip                     any other flip (a bar allowed)
#   jump_onto_desk           any other task onto a desk
#   jump_over_obstacle       a front or rear jump over a ground obstacle (a bar allowed)
#   side_jump_over_obstacle  any other task over a ground obstacle: left and right jumps (a bar allowed)
#   jump_under_bar           any other task with a bar
#   jump                     the rest: no obstacle, onto the ground (plain jumps, yaw spins)
# Every class is required, with every field:
#   use_plan_flight: the plan's swing in flight (the planner plans the tuck and untuck with the posture's
#     composite inertia); false: the configured tuck above.
#   attitude_lead_time: s, the landing posture placed for the attitude this far ahead at the measured rate (a
#     flip still turns 10-12 rad/s when its feet reach the ground).
#   trailing_feet_raise: m (world z), the feet of the trailing legs (hips rising with the rotation) held this
#     much higher: an under-rotated flip, or a short flat flight under a bar touching down nose-up, would put
#     them down first, and their push would add to the rotation.
#   trailing_feet_level_gain: plus this fraction of their hip's drop below B at the attitude predicted for
#     contact, at most another trailing_feet_raise (an under-rotated flip has those hips low).
#   landing_posture_from_plan: the plan's touchdown joints as the landing posture, instead of the one above (the
#     planner checked them against the desk or obstacle: on the 27 cm desk the stand footprint would put the
#     rear feet short of the edge).
#   flight_clock_from_measured_fall: the flight reference on a clock that reaches the planned touchdown when the
#     measured ballistic fall reaches the planned touchdown height (a take-off steeper than planned flies
#     longer; on the planned clock the legs would unfold that much early).
#   untuck_from_plan: the plan's swing all the way to the planned touchdown (the planner checked its untuck
#     against the obstacle), then its touchdown joints held until contact, instead of the untuck into the
#     landing posture re-placed by attitude and speed (which can sweep the window's rear thighs through the
#     wall or, placed ahead for the speed, put them on the ground). Needs use_plan_flight.
task_profiles:
  flip_onto_desk:
    use_plan_flight: true
    attitude_lead_time: 0.03
    trailing_feet_raise: 0.03
    trailing_feet_level_gain: 0.5
    landing_posture_from_plan: true
    flight_clock_from_measured_fall: false
    untuck_from_plan: false
  flip_over_obstacle:
    use_plan_flight: true
    attitude_lead_time: 0.03
    trailing_feet_raise: 0.03
    trailing_feet_level_gain: 0.5
    landing_posture_from_plan: true
    flight_clock_from_measured_fall: false
    untuck_from_plan: false
  flip:
    use_plan_flight: true
    attitude_lead_time: 0.03
    trailing_feet_raise: 0.03
    trailing_feet_level_gain: 0.5
    landing_posture_from_plan: false
    flight_clock_from_measured_fall: false
    untuck_from_plan: false
  jump_onto_desk:
    use_plan_flight: true
    attitude_lead_time: 0.0
    trailing_feet_raise: 0.0
    trailing_feet_level_gain: 0.0
    landing_posture_from_plan: true
    flight_clock_from_measured_fall: false
    untuck_from_plan: false
  jump_over_obstacle:
    use_plan_flight: true
    attitude_lead_time: 0.0
    trailing_feet_raise: 0.0
    trailing_feet_level_gain: 0.0
    landing_posture_from_plan: true
    flight_clock_from_measured_fall: true
    untuck_from_plan: true
  side_jump_over_obstacle:
    use_plan_flight: true
    attitude_lead_time: 0.0
    trailing_feet_raise: 0.0
    trailing_feet_level_gain: 0.0
    landing_posture_from_plan: true
    flight_clock_from_measured_fall: false
    untuck_from_plan: false
  jump_under_bar:
    use_plan_flight: true
    attitude_lead_time: 0.0
    trailing_feet_raise: 0.03
    trailing_feet_level_gain: 0.0
    landing_posture_from_plan: false
    flight_clock_from_measured_fall: false
    untuck_from_plan: false
  jump:
    use_plan_flight: true
    attitude_lead_time: 0.0
    trailing_feet_raise: 0.0
    trailing_feet_level_gain: 0.0
    landing_posture_from_plan: false
    flight_clock_from_measured_fall: false
    untuck_from_plan: false
# Body impedance landing: after touchdown the feet stay where they landed and the joint targets are the IK of
# a body trajectory that starts at the measured touchdown state (velocity, attitude, rotation rate) and settles
# critically damped onto the stand above the landed footprint, level (false: joint-space posture -> stand).
landing_body_tracking: true
landing_body_settle_rate: 8.0    # 1/s horizontal: from 1.5 m/s the target travels 1.5/8/e = 7 cm before it stops
landing_body_settle_rate_z: 12.0 # 1/s vertical
landing_rotation_settle_rate: 10.0  # 1/s roll and pitch back to level (10 rad/s: 0.37 rad overshoot)
# Touchdown detection from the measured leg state: vertical ground force estimated from the joint torques
# (f = -J^-T tau_est, world z) or the knee pushed past its command, counted only while the IMU's specific
# force shows an impact (in free fall it reads < 1 m/s^2, at contact 15-60 m/s^2 in MuJoCo). Without an
# accelerometer (touchdown_min_specific_force: 0) the cues arm when the untuck has finished.
touchdown_force_threshold: 20.0  # N per leg
touchdown_knee_deflection: 0.25  # rad
touchdown_min_specific_force: 4.0  # m/s^2 (0 = back end without accelerometer)
touchdown_arm_joint_speed: 4.0   # rad/s: the cues arm after the untuck once every joint is slower than this
touchdown_arm_timeout: 0.0       # s after the untuck ramp: arm anyway. 0 = arm at the ramp end; the planned flights
                                 # need no wait, and waiting delays an early contact. The configured tuck
                                 # (use_plan_flight: false) swings harder: 0.04 keeps its untuck from reading as contact
touchdown_min_flight_time: 0.05  # s after take-off
touchdown_confirm_time: 0.002    # s a cue must persist
touchdown_late_timeout: 0.25     # s after the planned touchdown without contact: land anyway
# Landing: Eq. 16 low-pass of the joint command, alpha = exp(-Ts / t) with Ts the control period.
landing_filter_time_constant: 0.03   # s
landing_stiffness_ramp_time: 0.1     # s, landing kp ramps from landing_initial_stiffness x kp to kp (0 = off):
                                     # the legs catch the impact as dampers, stiffen as it is absorbed
landing_initial_stiffness: 0.2
landing_stand_blend_duration: 0.4    # s, landing posture -> stand (the filter's input)
settle_duration: 0.5                 # s after touchdown before the standing check may hand over
settle_timeout: 3.0                  # s after touchdown: still not standing -> Damping

# Library selection (jump::TrajectoryLibrary::select).
selector_tolerance: 1.0          # normalised feature distance (docs/library.md): beyond it, refused
# Accuracy band: entries matching the task this closely in every feature count as the requested jump and the
# least energy among them wins; otherwise the nearest entry within selector_tolerance (docs/library.md).
selector_accuracy_distance: 0.02 # m, landing distance
selector_accuracy_rotation: 0.0349066  # rad (2 deg), rotation
selector_accuracy_height: 0.01   # m, landing height and obstacle heights
selector_accuracy_position: 0.02 # m, obstacle extents and desk edge
allow_uncertified: false         # refuse library entries the simulator has not certified (safe default for a robot);
                                 # jump_ctrl --allow-uncertified or --synthetic-library lift it
min_success_rate: 0.95           # with allow_uncertified false: refuse entries whose randomized certification
                                 # (sim_jump --certify --robust N) lands in fewer of its rollouts

# Jump command validation (in addition to jump::validateTask).
max_command_distance: 1.5        # m
max_command_rotation: 7.0        # rad
max_landing_height: 0.5          # m

# Safety.
max_tilt_outside_rotation: 0.8   # rad, roll/pitch limit when no rotation is planned
max_rotation_error_landing: 1.2  # rad, attitude error vs the plan's final attitude after touchdown
max_attitude_error_stance: 0.5   # rad, attitude error vs the plan during blend and push
joint_limit_margin: 0.0          # rad, q_des clamped to [q_min + m, q_max - m]
max_joint_speed_factor: 1.5      # |qd| above factor * joint_speed_max -> Damping
# Joint-frame gain limits per joint [ab/ad, hip, knee]: the command clamp, and every gain above must lie within
# them. They are what the motors apply: the firmware's KP_MAX 500 / KD_MAX 5 (config/robot_interface/can.yaml,
# motor frame) times ratio^2 at the joint (knee belt 1.555: 1209 / 12.09). The firmware clamps anything above
# silently, so a larger gain would run in the simulator and not on the robot; jump_ctrl --backend can refuses
# limits its motor models cannot apply.
max_kp: [500.0, 500.0, 1209.0]   # Nm/rad
max_kd: [5.0, 5.0, 12.0]         # Nm s/rad
