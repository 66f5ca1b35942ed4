# Emulated robot on virtual CAN (vcan0..vcan4, qemu guest of scripts/can/run_hil.sh): the same motors,
# ranges and mapping as can.yaml (a test checks they agree); only interfaces and timing differ. Timing is
# lenient because the guest runs under TCG emulation, many times slower than the robot's computer.
# Motor frame = the motor controller's output shaft (after its 6:1 planetary). Joint frame = Cheetah-Software
# joint angles (ab/ad about +x of B, hip and knee about -y of B). Units SI, angles rad.
bitrate: 1000000          # bit/s on every bus (the budget the benchmark is set against)
master_id: 0              # CAN id of every motor reply (the motor id is byte 0 of the reply)

# Value ranges of the fixed-point fields per motor model / firmware build (they differ between builds).
motor_models:
  mini_cheetah:           # Ben Katz's firmware defaults (P_MAX 12.5, V_MAX 65, KP_MAX 500, KD_MAX 5, T_MAX 18)
    position: [-12.5, 12.5]   # rad
    velocity: [-65.0, 65.0]   # rad/s
    kp: [0.0, 500.0]          # Nm/rad
    kd: [0.0, 5.0]            # Nm s/rad
    torque: [-18.0, 18.0]     # Nm
  mini_cheetah_24nm:      # firmware rebuilt with T_MAX 24 for the paper's extended torque (paper IV-A)
    position: [-12.5, 12.5]
    velocity: [-65.0, 65.0]
    kp: [0.0, 500.0]
    kd: [0.0, 5.0]
    torque: [-24.0, 24.0]

# One leg per bus.
buses:
  FR: vcan0
  FL: vcan1
  RR: vcan2
  RL: vcan3

# Motors per joint type; ratio = motor output turns per joint turn (the knee's belt: 9.33 / 6).
motors:
  abad: {id: 1, model: mini_cheetah_24nm, ratio: 1.0}
  hip:  {id: 2, model: mini_cheetah_24nm, ratio: 1.0}
  knee: {id: 3, model: mini_cheetah, ratio: 1.555}   # 24 Nm at the joint is 15.4 Nm at the motor

# q_joint = sign * p_motor / ratio + offset. Signs per leg [abad, hip, knee]: motors of the left and right legs
# are mirror images, so the same joint motion turns them in opposite directions.
joint_sign:
  FR: [-1, -1, -1]
  FL: [-1,  1,  1]
  RR: [ 1, -1, -1]
  RL: [ 1,  1,  1]
# Joint angle (rad) at which each motor reads zero: the calibration pose its zero was set in (legs hanging
# straight down, knees against their extension stop at 0.3 rad).
joint_offset:
  FR: [0.0, 0.0, 0.3]
  FL: [0.0, 0.0, 0.3]
  RR: [0.0, 0.0, 0.3]
  RL: [0.0, 0.0, 0.3]

timing:
  control_period_s: 0.001        # 1 kHz controller tick
  reply_deadline_s: 0.25         # emulated guest on a shared host: the vCPU can be starved for tens of ms
  special_frame_timeout_s: 0.5
  special_frame_attempts: 3
  missed_ticks_to_fault: 3       # a silent motor is declared lost after 3 ticks
  realtime: false                # lock-step with the emulator: no wall-clock sleeping

# IMU side channel (not a motor bus): body state frames, ids base_id .. base_id + 4.
imu:
  enabled: true
  interface: vcan4
  base_id: 0x100
  missed_ticks_to_fault: 20
  synchronous: true # the emulator sends one sample per tick right after the replies: wait for it

# Replies decoding to joint values beyond these are dropped and counted.
reply_checks:
  position_margin_rad: 0.5       # beyond the robot's joint limits
  velocity_limit_factor: 2.0     # times the robot's joint speed limits

zero_on_enable: false            # set-zero only ever in the calibration pose
