# The kitting cell of Rofalis et al. 2016 (kittwin's paper cell). Units are in the key names:
# cell-level positions in metres (_m), part outlines and box sizes in millimetres (_mm), angles
# in degrees (_deg), pixels (_px). World frame W = the UR10 base frame, z up, table top at z = 0.
# Where each number comes from: assets/README.md and docs/architecture.md (## Geometry and scene).
name: paper_cell
description: UR10 + Robotiq 3F + wrist Carmine, seven printed parts and their kitting box
seed: 2016
iterations: 50          # the paper ran 50 iterations of the whole set (350 attempts)
backend: sim

robot:
  arm_urdf: ../assets/robots/ur10.urdf
  gripper_urdf: ../assets/robots/robotiq_3f.urdf
  base_xyz_m: [0.0, 0.0, 0.0]     # W is the base frame
  base_rpy_deg: [0.0, 0.0, 0.0]

table:
  size_m: [1.8, 1.6, 0.04]
  top_centre_m: [0.45, 0.0, 0.0]  # top face at z = 0: x -0.45..1.35, y -0.8..0.8

part_set: ../assets/parts/paper_set.yaml

# Coarse areas only, as the paper's system knew them. The whole footprint of every part, and the
# whole box plate, lie inside their area; yaw is drawn uniformly in yaw_deg.
parts_area:
  x_m: [0.40, 0.80]
  y_m: [-0.65, -0.20]
  yaw_deg: [-180.0, 180.0]
box_area:
  x_m: [0.45, 0.85]
  y_m: [0.15, 0.60]
  yaw_deg: [-30.0, 30.0]

box:
  clearance_mm: 4.5       # total gap, 2.25 mm a side (paper: "a 4-5 mm gap around placed objects")
  depth_fraction: 0.55    # pocket depth = 0.55 x part height
  wall_mm: 12.0           # at least 12 mm of plate between pockets and to the rim
  floor_mm: 8.0           # under the deepest pocket

camera:                   # Primesense Carmine 1.09 depth stream, 640 x 480
  width_px: 640
  height_px: 480
  fx_px: 583.0            # 2 atan(320 / 583) = 57.5 deg horizontal field of view
  fy_px: 579.0            # 2 atan(240 / 579) = 45.0 deg vertical field of view
  cx_px: 319.5            # principal point at the image centre
  cy_px: 239.5
  mount_xyz_m: [0.0, 0.095, 0.035]  # X_FC: on the wrist behind the gripper (CONTRACTS.md)
  mount_rpy_deg: [0.0, 0.0, 0.0]    # looking along the tool axis
  min_range_m: 0.35
  max_range_m: 1.4
  baseline_m: 0.075       # projector-camera baseline of the structured-light sensor
  noise:
    enabled: true
    quantization: true
    axial: true
    lateral: true
    shadows: true

# Camera poses (OpenCV frame: z to the target, image_up = the world direction shown upwards).
views:
  - name: parts_overview  # 0.80 m above the parts area's centre: sees 0.88 x 0.66 m of table
    eye_m: [0.60, -0.425, 0.80]
    target_m: [0.60, -0.425, 0.0]
    image_up: [1.0, 0.0, 0.0]
  - name: box_overview    # 0.80 m above the box area's centre
    eye_m: [0.65, 0.375, 0.80]
    target_m: [0.65, 0.375, 0.0]
    image_up: [1.0, 0.0, 0.0]
  - name: close_top       # 0.62 m above the parts area's centre (part tops beyond the 0.55 m cut)
    eye_m: [0.60, -0.425, 0.62]
    target_m: [0.60, -0.425, 0.0]
    image_up: [1.0, 0.0, 0.0]

# Stage parameters: flattened to dotted keys; each consumer declares and checks its own keys.
vision:
  near_cut_m: 0.55        # paper: points closer than 55 cm (the gripper) are removed
  beyond_first_m: 0.15    # paper: points 15 cm beyond the first object are removed
  area_ratio_min: 0.9     # area tolerance: hole area / object area must lie in [min, max]
  area_ratio_max: 1.8
  expected_gap_m: 0.00225 # clearance per side the box gives (cell description)

strategy:
  paper:                  # keys for --strategy paper only (improved: docs/benchmark.md)
    global_matching: false  # paper: greedy matching
    robust_icp: false       # paper: one ICP from the identity
    max_grasps: 2           # paper: grasp, measure the shift, grasp again
  close_look_height_m: 0.62

planning:
  planner: RRTConnect
  link_padding_m: 0.004     # every arm and gripper shape grown by 4 mm
  obstacle_margin_m: 0.003  # perceived outlines grown by 3 mm (their error is ~1-2 mm)
  # Joint limits of the time parameterisation: within the UR10's 120 deg/s (base, shoulder) and
  # 180 deg/s (the others); twice URScript movej's default of 1.05 rad/s, 1.4 rad/s^2. Measured
  # over 50 iterations of `improved` against the defaults: 26 % less simulated time, 10 fewer
  # lost grasps (a wrist turn turns a held part less when it is quick), 276/344 against 272/346.
  max_joint_velocity: 2.0
  max_joint_acceleration: 3.0

physics:
  step_s: 0.004166666666666667   # 240 Hz
  margin_m: 0.0005               # collision margin, hulls shrunk by it (engineering notes)

# Camera calibration (kittwin calibrate, docs/hardware.md): a printed chessboard laid on the
# table between the parts area and the box area, and the views the arm takes of it. The plate
# is not a physics body (3 mm thick, nothing touches it); only the calibration renders it.
calibration:
  plate:
    inner_corners: [9, 6]   # 10 x 7 squares
    square_mm: 25.0
    border_mm: 20.0         # white margin: the plate is 290 x 215 mm
    thickness_mm: 3.0
    centre_m: [0.65, -0.025]
    yaw_deg: 0.0
  poses: 25                    # seeds 1-5: 18-23 used, mount to 1.0 mm and 0.08 deg
  view_height_m: [0.35, 0.65]  # camera above the plate's face
  tilt_max_deg: 45.0           # steep views pin the focal length (25 deg: mount to 3.4 mm)

# How the simulated cell differs from its description (off here: the whole error model is
# switched on together). hand_eye: a bracket bolted on by hand (docs/hardware.md).
errors:
  hand_eye:
    enabled: false
    translation_mm: 2.0     # per flange axis, 1 sigma
    rotation_deg: 0.5       # per axis, 1 sigma
