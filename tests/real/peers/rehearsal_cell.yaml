# Test scene of tests/real/rehearsal_test.cc: the example real cell with one rectangular part,
# so the whole kitting task runs for one part over the real backends' wire protocols.
name: real_cell_rehearsal
description: UR10 + Robotiq 3-finger + wrist Carmine 1.09, as in Rofalis et al. 2016
seed: 1
iterations: 1
backend: real

robot:
  arm_urdf: ../../../assets/robots/ur10.urdf
  gripper_urdf: ../../../assets/robots/robotiq_3f.urdf
  base_xyz_m: [0.0, 0.0, 0.0]     # world = robot base frame
  base_rpy_deg: [0.0, 0.0, 0.0]

table:                             # MEASURE: the table top around the robot
  size_m: [1.6, 1.2, 0.8]
  top_centre_m: [0.4, 0.0, 0.0]

parts:
  - name: "block"
    height_mm: 25.0
    mass_g: 40.0
    friction: 0.6
    rotationally_symmetric: false
    outline_mm: [[-30, -20], [30, -20], [30, 20], [-30, 20]]

# Coarse areas (robot base frame, m / deg): where the parts lie and where the box stands.
parts_area:                        # MEASURE
  x_m: [0.35, 0.95]
  y_m: [-0.55, -0.05]
  yaw_deg: [-180.0, 180.0]
box_area:                          # MEASURE
  x_m: [0.35, 0.95]
  y_m: [0.05, 0.55]
  yaw_deg: [-20.0, 20.0]

box:
  clearance_mm: 2.25
  depth_fraction: 0.5
  wall_mm: 8.0
  floor_mm: 4.0

camera:                            # Carmine 1.09 at VGA (the twin's model of it)
  width_px: 640
  height_px: 480
  fx_px: 583.0
  fy_px: 579.0
  cx_px: 320.0
  cy_px: 240.0
  mount_xyz_m: [0.0, 0.095, 0.035]   # keep equal to hardware.hand_eye below
  mount_rpy_deg: [0.0, 0.0, 0.0]
  min_range_m: 0.35
  max_range_m: 1.4
  baseline_m: 0.075
  noise: {enabled: true, quantization: true, axial: true, lateral: true, shadows: true}

views:
  - {name: parts_overview, eye_m: [0.65, -0.30, 0.75], target_m: [0.65, -0.30, 0.0], image_up: [1, 0, 0]}
  - {name: box_overview, eye_m: [0.65, 0.30, 0.75], target_m: [0.65, 0.30, 0.0], image_up: [1, 0, 0]}

# The real hardware. Flattened to dotted keys (arm.host, ...) and read by src/real
# (ParseRealCellConfig): unknown keys and bad values are errors naming the key (exit code 2).
hardware:
  arm:
    host: 192.168.1.10            # MEASURE: the UR controller's address
    rtde_port: 30004
    script_port: 30002            # secondary interface; receives the kittwin_control program
    connect_timeout_s: 2.0
    watchdog_s: 0.1               # a state package later than this = connection lost -> stop
    script_start_timeout_s: 3.0
    ack_timeout_s: 0.5
    settle_timeout_s: 2.0
    stream_stall_timeout_s: 0.5   # robot side: no new setpoint for longer -> stopj (0.1 on the real
                                  # cell; here the host and the served twin share a loaded test
                                  # machine, where either can sleep past 0.1 s)
    time_scale: 4.0               # first runs 4x slower than planned; 1.0 once trusted
    servo_lookahead_s: 0.1
    servo_gain: 300
    stop_decel_rad_s2: 2.0
    start_tolerance_rad: 0.02
    arrival_tolerance_rad: 0.01   # actual joints vs the target once the arm reports done
    max_joint_speed_rad_s: 0.5    # speed cap: trajectories faster than this are refused
    max_tcp_speed_m_s: 0.25
    joint_min_rad: [-6.2832, -3.1416, -3.1416, -6.2832, -6.2832, -6.2832]
    joint_max_rad: [6.2832, 0.0, 3.1416, 6.2832, 6.2832, 6.2832]
  workspace:                      # MEASURE: box the flange origin must stay in (base frame, m)
    min_m: [-1.0, -0.8, 0.03]     # the twin starts at its home, flange x = -0.688 m
    max_m: [1.1, 0.8, 1.0]
  gripper:
    host: 192.168.1.11            # MEASURE: the gripper's Modbus TCP address
    port: 502
    unit_id: 2
    response_timeout_s: 0.5
    poll_period_s: 0.01
    mode_change_timeout_s: 5.0
  camera:
    device: any                   # "any" = the first OpenNI2 device; or a recording .oni path
    width: 640
    height: 480
    fps: 30
    colour: true
    registration: false
    frame_timeout_s: 2.0
    oni_repeat: false
  hand_eye:                       # MEASURE: camera (OpenCV axes) in the flange frame, calibrated
    translation_m: [0.0, 0.095, 0.035]
    rpy_rad: [0.0, 0.0, 0.0]
