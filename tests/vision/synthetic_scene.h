// Test support: synthetic depth frames of extruded polygons (parts on a table, a plate with
// pocket holes, a gripper near the camera), ray cast exactly, with optional structured-light-like
// noise (axial noise after Nguyen et al., mm quantisation, projector shadows, dropouts). Also a
// seven-part set like the paper's and random layouts of it. Test-only: no project code uses it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/depth_frame.h"
#include "common/rng.h"

namespace kittwin::vision::testing {

using Ring = std::vector<Eigen::Vector2d>;

struct Prism {
  Ring outer;               // CCW, W xy, m
  std::vector<Ring> holes;  // any orientation
  double z0 = 0, z1 = 0;    // bottom and top, W z, m
};

struct NoiseOptions {
  bool enabled = false;
  double sigma_scale = 1.0;     // times Nguyen's axial sigma
  bool shadows = true;          // projector 7.5 cm along camera x
  double dropout_rate = 0.002;  // fraction of pixels starting a no-data blob
  double max_range_m = 1.4, min_range_m = 0.35;
};

struct Scene {
  std::vector<Prism> prisms;
  double ground_z = -0.75;  // the floor under the table
};

CameraIntrinsics DefaultIntrinsics();  // 640x480, 57.5 x 45 deg

/// Ray casts the scene (640x480 Carmine-like intrinsics unless K given).
PosedFrame Render(const Scene& scene, const Pose& X_WC, const NoiseOptions& noise, Rng& rng,
                  const CameraIntrinsics& K = DefaultIntrinsics());

/// A camera above (x, y) at height z looking down (camera z = -W z), image x along W x rotated
/// by yaw; tilted by `tilt_rad` about the camera x axis.
Pose LookDown(double x, double y, double z, double yaw_rad = 0, double tilt_rad = 0);

/// A part of the set: outline in its own frame (centroid at the origin), height.
struct PartShape {
  std::string name;
  Ring outline;
  double height_m;
  bool elongated;  // PCA axis well defined
  bool round;
};

/// Seven parts like the paper's: No.3 a cylinder, No.6 a rectangle, No.4/No.7 an L and a T,
/// No.1/No.2/No.5 with detailed perimeters (No.2 and No.5 small).
std::vector<PartShape> PaperLikeParts();

/// Outline grown by `delta` m (round joins).
Ring Offset(const Ring& r, double delta);
Ring Transform(const Ring& r, double x, double y, double yaw);
Eigen::Vector2d Centroid(const Ring& r);
double Area(const Ring& r);

struct Placed {
  int part;
  double x, y, yaw;
};

struct Layout {
  std::vector<Placed> parts;    // on the table (top at height_m)
  std::vector<Placed> pockets;  // pocket centres in W (plate top at box_top_z)
  double box_x = 0, box_y = 0, box_yaw = 0;
  double box_top_z = 0.03;
  double pocket_depth_fraction = 0.8;
};

/// Parts in a 3x3 grid around (px, py) (7 of 9 cells, jitter, random yaw); the box plate (with
/// one pocket per part, gap 2.25 mm per side) at (bx, by) with random yaw within +-box_yaw_max.
Layout RandomLayout(const std::vector<PartShape>& parts, Rng& rng, double px, double py,
                    double bx, double by, double box_yaw_max = 0.3);

/// Table (top z = 0, 1.6 x 1.2 m centred at the origin), parts, box plate, pocket floors.
Scene BuildScene(const std::vector<PartShape>& parts, const Layout& layout, double gap_m = 0.00225,
                 bool with_gripper = true, const Pose* X_WC_for_gripper = nullptr);

}  // namespace kittwin::vision::testing
