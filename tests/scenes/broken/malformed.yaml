# BROKEN: an unclosed bracket in parts_area.x_m.
name: minimal
seed: 7
iterations: 3
backend: sim
robot:
  arm_urdf: ../../../assets/robots/ur10.urdf
  gripper_urdf: ../../../assets/robots/robotiq_3f.urdf
  base_xyz_m: [0.0, 0.0, 0.0]
  base_rpy_deg: [0.0, 0.0, 0.0]
table:
  size_m: [1.8, 1.6, 0.04]
  top_centre_m: [0.45, 0.0, 0.0]
parts:
  - name: square
    outline_mm: [[0, 0], [50, 0], [50, 50], [0, 50]]
    height_mm: 20
    mass_g: 30
    friction: 0.45
    rotationally_symmetric: false
  - name: ell
    outline_mm: [[0, 0], [70, 0], [70, 25], [25, 25], [25, 60], [0, 60]]
    height_mm: 25
    mass_g: 40
    friction: 0.45
    rotationally_symmetric: false
parts_area:
  x_m: [0.40, 0.80
  y_m: [-0.65, -0.20]
  yaw_deg: [-180, 180]
box_area:
  x_m: [0.45, 0.85]
  y_m: [0.15, 0.60]
  yaw_deg: [-30, 30]
box:
  clearance_mm: 4.5
  depth_fraction: 0.55
  wall_mm: 12
  floor_mm: 8
camera:
  width_px: 640
  height_px: 480
  fx_px: 583
  fy_px: 579
  cx_px: 319.5
  cy_px: 239.5
  mount_xyz_m: [0.0, 0.095, 0.035]
  mount_rpy_deg: [0, 0, 0]
  min_range_m: 0.35
  max_range_m: 1.4
  baseline_m: 0.075
  noise: {enabled: true, quantization: true, axial: false, lateral: true, shadows: false}
views:
  - name: parts_overview
    eye_m: [0.60, -0.425, 0.80]
    target_m: [0.60, -0.425, 0.0]
    image_up: [1, 0, 0]
vision:
  near_cut_m: 0.55
  nested: {a: 1, b: [0.1, 0.2, 0.3]}
physics:
  step_s: 0.001
