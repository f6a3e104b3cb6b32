// The calibration plate of a scene's calibration: section as the sim camera sees it: a white
// slab of thickness_m on the table with black squares 0.2 mm above its top face. Not a physics
// body: it is thin and only the camera looks at it (`kittwin calibrate` moves the arm high above
// it). Also the plate's true pose, for tests.
#pragma once

#include <vector>

#include "geometry/mesh.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace kittwin::sim {

class CalibrationPlate {
 public:
  /// Throws InputError when the scene has no calibration: section.
  explicit CalibrationPlate(const scene::Scene& scene);
  CalibrationPlate(const CalibrationPlate&) = delete;
  CalibrationPlate& operator=(const CalibrationPlate&) = delete;

  /// The plate's top face centre P in W (x along the board's columns, z up).
  const Pose& X_WP() const { return X_WP_; }
  /// The slab and the squares, posed (valid while this plate lives).
  std::vector<render::PosedMesh> Meshes() const;

 private:
  Pose X_WP_ = Pose::Identity();
  geometry::TriangleMesh slab_, squares_;
};

}  // namespace kittwin::sim
