# A stand-in for scenes/paper_cell.yaml (used by the render benchmark while that file is absent):
# the paper part set, a table, the Carmine and the two overviews. Paths relative to this file.
name: camera_fallback_cell
seed: 2016
iterations: 10
backend: sim
robot:
  arm_urdf: ../../assets/robots/ur10.urdf
  gripper_urdf: ../../assets/robots/robotiq_3f.urdf
  base_xyz_m: [0, 0, 0]
  base_rpy_deg: [0, 0, 0]
table:
  size_m: [1.6, 1.4, 0.05]
  top_centre_m: [0.5, 0, 0]
part_set: ../../assets/parts/paper_set.yaml
parts_area: {x_m: [0.35, 0.85], y_m: [-0.6, -0.15], yaw_deg: [-180, 180]}
box_area: {x_m: [0.35, 0.95], y_m: [0.1, 0.65], yaw_deg: [-10, 10]}
box: {clearance_mm: 4.5, depth_fraction: 0.55, wall_mm: 12, floor_mm: 8}
camera:
  width_px: 640
  height_px: 480
  fx_px: 583.0
  fy_px: 579.0
  cx_px: 319.5
  cy_px: 239.5
  mount_xyz_m: [0, 0.095, 0.035]
  mount_rpy_deg: [0, 0, 0]
  min_range_m: 0.35
  max_range_m: 1.4
  baseline_m: 0.075
  noise: {enabled: true, quantization: true, axial: true, lateral: true, shadows: true}
views:
  - {name: parts_overview, eye_m: [0.6, -0.375, 0.8], target_m: [0.6, -0.375, 0.0], image_up: [1, 0, 0]}
  - {name: box_overview, eye_m: [0.65, 0.375, 0.8], target_m: [0.65, 0.375, 0.0], image_up: [1, 0, 0]}
