// The cell description: robot mount, table, parts, kitting box, camera, views, the coarse areas
// where parts and box lie, and the stage parameters, loaded STRICTLY from YAML. Everything is in
// SI units (m, rad, kg) in the world frame W (UR10 base, z up); YAML keys carry their units.
// LoadScene throws InputError naming the file, the key path (parts[2].height_mm) and the value.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/depth_frame.h"
#include "common/params.h"
#include "common/pose.h"
#include "geometry/mesh.h"
#include "geometry/polygon.h"
#include "geometry/prism.h"

namespace kittwin::scene {

/// A printed part: a prism over its footprint. Frame P: origin at the footprint's area centroid
/// on the bottom face, z up. `mesh` and `pieces` are in P; pieces are the exact convex partition
/// of the footprint extruded from z = 0 to height_m (their union is the part).
struct PartSpec {
  std::string name;
  geometry::Polygon footprint;  // in P, centroid at the origin
  double height_m = 0.0;
  double mass_kg = 0.0;
  double friction = 0.5;
  bool rotationally_symmetric = false;  // any yaw fits its pocket (a cylinder)
  geometry::TriangleMesh mesh;          // visual mesh in P
  std::vector<geometry::ConvexPrism> pieces;
  std::filesystem::path source;  // the outline file or mesh it came from
  std::string family;            // optional `family:` of its entry (generated sets), else ""
};

/// One pocket of the kitting box. Frame H: origin at the pocket outline's centroid, at the box's
/// top face, z up. `outline` (in H) is the part's footprint offset by clearance/2; the pocket
/// floor is at z = -depth_m in H. X_HP is where part `part` sits with a uniform gap on the
/// floor (it differs from (0,0,-depth) only by the small centroid shift of the offset).
struct Pocket {
  int part = -1;
  Pose X_BH = Pose::Identity();
  geometry::Polygon outline;
  double depth_m = 0.0;
  Pose X_HP = Pose::Identity();
};

/// The kitting box: a plate of size_m (x, y, z) with one pocket per part. Frame B: origin at the
/// plate's centre on its bottom face, z up. `mesh` and `pieces` (a floor slab, the plate minus
/// the pockets split into convex prisms, fillers under shallower pockets) are in B.
struct BoxSpec {
  double clearance_m = 0.0045;  // total gap (both sides) between a part and its pocket
  double depth_fraction = 0.55;
  double wall_m = 0.012;   // minimum wall between pockets and to the rim
  double floor_m = 0.008;  // material under the deepest pocket
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  std::vector<Pocket> pockets;
  geometry::TriangleMesh mesh;
  std::vector<geometry::ConvexPrism> pieces;
};

/// A coarse region of the table (x, y in W) and the allowed yaw range of what lies there. The
/// whole footprint (of every part, or of the box plate) must lie inside [min_xy, max_xy].
struct Area {
  Eigen::Vector2d min_xy = Eigen::Vector2d::Zero();
  Eigen::Vector2d max_xy = Eigen::Vector2d::Zero();
  double yaw_min_rad = 0.0;
  double yaw_max_rad = 0.0;
  Eigen::Vector2d center() const { return 0.5 * (min_xy + max_xy); }
};

/// Which terms of the structured-light sensor model are on (all require enabled).
struct NoiseSpec {
  bool enabled = true;
  bool quantization = true;
  bool axial = true;
  bool lateral = true;
  bool shadows = true;
};

/// The eye-in-hand depth camera: intrinsics, pose in the flange frame, working range, the
/// projector-camera baseline of the structured-light sensor, and the noise switches.
struct CameraSpec {
  CameraIntrinsics K;
  Pose X_FC = Pose::Identity();
  double min_range_m = 0.35;
  double max_range_m = 1.4;
  double baseline_m = 0.075;
  NoiseSpec noise;
  /// camera.calibration_file: the result of `kittwin calibrate` the task uses instead of K and
  /// X_FC above (empty: the nominal ones). Resolved, not read, by the scene loader.
  std::filesystem::path calibration_file;
};

/// A printed chessboard lying on the table: cols x rows inner corners, square_m squares, a white
/// border of border_m around the (cols + 1) x (rows + 1) squares. Frame P: the plate's top face
/// centre, x along the cols, z up; its pose in W is (centre_xy, table top, yaw).
struct CalibrationPlateSpec {
  int cols = 9, rows = 6;
  double square_m = 0.025;
  double border_m = 0.02;
  double thickness_m = 0.003;
  Eigen::Vector2d centre_xy = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;
  /// Extent of the plate in x and y (m).
  Eigen::Vector2d size_m() const {
    return {(cols + 1) * square_m + 2 * border_m, (rows + 1) * square_m + 2 * border_m};
  }
};

/// The scene's calibration: section (optional): the plate and the views `kittwin calibrate`
/// takes of it, camera heights above the plate and the largest tilt of the view from vertical.
struct CalibrationSpec {
  bool present = false;
  CalibrationPlateSpec plate;
  int poses = 15;
  double height_min_m = 0.45, height_max_m = 0.65;
  double tilt_max_rad = 25.0 * M_PI / 180.0;
};

/// errors.hand_eye: the true camera mount differs from camera.mount_* by a draw (per axis
/// N(0, sigma) in translation, and per axis of a rotation vector) from the run's seed.
struct HandEyeErrorSpec {
  bool enabled = false;
  double translation_sigma_m = 0.0;
  double rotation_sigma_rad = 0.0;
};

/// The errors: section (optional): how the simulated cell differs from its description.
struct ErrorSpec {
  HandEyeErrorSpec hand_eye;
};

/// A named camera pose in W (OpenCV camera frame) used for overview and close-up shots.
struct View {
  std::string name;
  Pose X_WC = Pose::Identity();
};

/// The table: a box of size_m whose top face centre is at X_WT.
struct TableSpec {
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  Pose X_WT = Pose::Identity();
};

struct Scene {
  std::filesystem::path file;  // the scene file it was loaded from
  std::string name;
  uint64_t seed = 0;
  int iterations = 1;
  TableSpec table;
  Pose X_WR = Pose::Identity();  // robot base in W (identity: W is the base frame)
  std::filesystem::path arm_urdf, gripper_urdf;
  std::vector<PartSpec> parts;
  std::filesystem::path part_set_file;  // the part-set file the parts came from ("" inline)
  BoxSpec box;
  Area parts_area, box_area;
  CameraSpec camera;
  std::vector<View> views;
  /// The view named `name`, or nullptr.
  const View* FindView(const std::string& name) const;
  std::string backend;  // "sim" or "real"
  CalibrationSpec calibration;
  ErrorSpec errors;
  ParamSet vision, strategy, planning, physics, hardware;
  /// z of the table top in W.
  double table_top_z() const { return table.X_WT.translation().z(); }
};

/// Loads a scene file. Strict: an unknown key, a wrong type, a missing file, an out-of-range
/// number or a missing required key throws InputError "FILE: KEY: value 'V' ..." (KEY as
/// parts[2].height_mm, with the line). Relative paths in the file are resolved against the
/// file's directory. The stage sections are flattened to dotted keys (their consumers check).
Scene LoadScene(const std::filesystem::path& path);

/// Loads a scene but does not require the URDF files to exist (tests of scenes alone); or with
/// another part set than the scene's (`part_set` non-empty: its parts replace the scene's
/// part_set or parts, the box is generated for them; a missing file throws InputError naming
/// option --parts).
struct LoadOptions {
  bool require_urdfs = true;
  std::filesystem::path part_set;
};
Scene LoadScene(const std::filesystem::path& path, const LoadOptions& options);

}  // namespace kittwin::scene
