# The object-agnostic scene: a part set that is not the paper's (a T, a holed hexagon, a cross,
# a crescent-like hook and a star from a mesh file), and the box the generator makes for it.
name: other_parts
seed: 11
iterations: 5
backend: sim
robot:
  arm_urdf: ../../assets/robots/ur10.urdf
  gripper_urdf: ../../assets/robots/robotiq_3f.urdf
  base_xyz_m: [0.0, 0.0, 0.0]
  base_rpy_deg: [0.0, 0.0, 0.0]
table:
  size_m: [1.8, 1.6, 0.04]
  top_centre_m: [0.45, 0.0, 0.0]
parts:
  - name: tee
    description: T, bar 80 x 22 mm, stem 22 x 50 mm
    outline_mm: [[-40, 0], [40, 0], [40, 22], [11, 22], [11, 72], [-11, 72], [-11, 22], [-40, 22]]
    height_mm: 24
    mass_g: 38
    friction: 0.45
    rotationally_symmetric: false
  - name: holed_hexagon
    description: hexagon 70 mm across corners with an off-centre 18 mm square hole
    outline_mm: [[35, 0], [17.5, 30.31], [-17.5, 30.31], [-35, 0], [-17.5, -30.31], [17.5, -30.31]]
    holes_mm:
      - [[0, -9], [0, 9], [18, 9], [18, -9]]
    height_mm: 30
    mass_g: 55
    friction: 0.45
    rotationally_symmetric: false
  - name: cross
    description: plus sign, arms 20 mm wide, 64 mm across
    outline_mm: [[-10, -32], [10, -32], [10, -10], [32, -10], [32, 10], [10, 10], [10, 32], [-10, 32], [-10, 10], [-32, 10], [-32, -10], [-10, -10]]
    height_mm: 22
    mass_g: 28
    friction: 0.45
    rotationally_symmetric: false
  - name: hook
    description: a J-like hook with a deep notch
    outline_mm: [[0, 0], [60, 0], [60, 70], [40, 70], [40, 20], [20, 20], [20, 35], [0, 35]]
    height_mm: 26
    mass_g: 42
    friction: 0.45
    rotationally_symmetric: false
  - name: star
    description: five-pointed star from an STL in millimetres (64 mm tip to tip, 22 mm high)
    mesh: meshes/star5.stl
    mesh_unit: mm
    mass_g: 25
    friction: 0.45
    rotationally_symmetric: false
parts_area:
  x_m: [0.40, 0.80]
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
  noise: {enabled: true, quantization: true, axial: true, lateral: true, shadows: true}
views:
  - name: parts_overview
    eye_m: [0.60, -0.425, 0.80]
    target_m: [0.60, -0.425, 0.0]
    image_up: [1, 0, 0]
  - name: box_overview
    eye_m: [0.65, 0.375, 0.80]
    target_m: [0.65, 0.375, 0.0]
    image_up: [1, 0, 0]
vision:
  near_cut_m: 0.55
  beyond_first_m: 0.15
planning:
  planner: RRTConnect
