#include "sim/calibration_plate.h"

#include "common/error.h"
#include "geometry/mesh_builders.h"

namespace kittwin::sim {

CalibrationPlate::CalibrationPlate(const scene::Scene& scene) {
  if (!scene.calibration.present)
    throw InputError(scene.file.string() + ": calibration: the section is missing (the plate)");
  const scene::CalibrationPlateSpec& p = scene.calibration.plate;
  const double top_z = scene.table_top_z() + p.thickness_m;
  X_WP_ = PoseFromXyzRpy(p.centre_xy.x(), p.centre_xy.y(), top_z, 0, 0, p.yaw_rad);
  const Eigen::Vector2d size = p.size_m();
  slab_ = geometry::MakeBox(Eigen::Vector3d(size.x(), size.y(), p.thickness_m));
  geometry::Transform(slab_, PoseFromXyzRpy(0, 0, -0.5 * p.thickness_m, 0, 0, 0));
  // (cols + 1) x (rows + 1) squares; square (a, b) is black when a + b is even, so the square
  // outside inner corner (0, 0) is black and the one outside the last corner white.
  const double s = p.square_m, lift = 2e-4;
  for (int a = 0; a <= p.cols; ++a) {
    for (int b = 0; b <= p.rows; ++b) {
      if ((a + b) % 2) continue;
      geometry::TriangleMesh sq = geometry::MakeBox(Eigen::Vector3d(s, s, lift));
      const double x = (a - 0.5 * p.cols) * s, y = (b - 0.5 * p.rows) * s;
      geometry::Transform(sq, PoseFromXyzRpy(x, y, 0.5 * lift, 0, 0, 0));
      geometry::Append(squares_, sq);
    }
  }
}

std::vector<render::PosedMesh> CalibrationPlate::Meshes() const {
  return {{&slab_, X_WP_, Eigen::Vector3f(0.95f, 0.95f, 0.95f)},
          {&squares_, X_WP_, Eigen::Vector3f(0.02f, 0.02f, 0.02f)}};
}

}  // namespace kittwin::sim
