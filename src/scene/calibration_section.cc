#include "scene/calibration_section.h"

#include <Eigen/Geometry>
#include <cmath>

#include "common/error.h"
#include "common/units.h"

namespace kittwin::scene {
namespace {


// The plate's corners in W (x, y).
std::vector<Eigen::Vector2d> PlateCorners(const CalibrationPlateSpec& p) {
  const Eigen::Vector2d h = 0.5 * p.size_m();
  const Eigen::Rotation2Dd R(p.yaw_rad);
  std::vector<Eigen::Vector2d> out;
  for (const auto& c : {Eigen::Vector2d(-h.x(), -h.y()), Eigen::Vector2d(h.x(), -h.y()),
                        Eigen::Vector2d(h.x(), h.y()), Eigen::Vector2d(-h.x(), h.y())})
    out.push_back(p.centre_xy + R * c);
  return out;
}

// Throws at plate.centre_m when the plate leaves the table or overlaps one of the areas.
void CheckPlacement(const YamlReader& plate, const CalibrationPlateSpec& p, const Scene& s) {
  const Eigen::Vector3d t = s.table.X_WT.translation();
  const Eigen::AlignedBox2d table(t.head<2>() - 0.5 * s.table.size_m.head<2>(),
                                  t.head<2>() + 0.5 * s.table.size_m.head<2>());
  Eigen::AlignedBox2d bounds;
  for (const auto& c : PlateCorners(p)) bounds.extend(c);
  if (!table.contains(bounds))
    plate.Fail("centre_m", "puts the plate (with yaw_deg and its size) off the table");
  for (const auto& [area, name] : {std::pair{&s.parts_area, "parts_area"},
                                   std::pair{&s.box_area, "box_area"}}) {
    const Eigen::AlignedBox2d a(area->min_xy, area->max_xy);
    const Eigen::AlignedBox2d o = a.intersection(bounds);
    if (!o.isEmpty() && (o.sizes().array() > 1e-9).all())
      plate.Fail("centre_m", std::string("puts the plate over the ") + name);
  }
  const Eigen::Vector3d c_R = s.X_WR.inverse() * Eigen::Vector3d(p.centre_xy.x(),
                                                                  p.centre_xy.y(), t.z());
  if (c_R.head<2>().norm() > 1.1)
    plate.Fail("centre_m", "is more than 1.1 m from the robot's base (the UR10 reaches 1.3 m)");
}

}  // namespace

void ReadCalibrationSection(const YamlReader& root, Scene& s) {
  if (!root.Has("calibration")) {
    root.Touch("calibration");
    return;
  }
  const YamlReader c = root.Map("calibration");
  CalibrationSpec& cal = s.calibration;
  cal.present = true;
  {
    const YamlReader p = c.Map("plate");
    const std::vector<double> n = p.Doubles("inner_corners", 2, 3, 40);
    if (n[0] != std::floor(n[0]) || n[1] != std::floor(n[1]))
      p.Fail("inner_corners", "must be two whole numbers [cols, rows]");
    cal.plate.cols = static_cast<int>(n[0]);
    cal.plate.rows = static_cast<int>(n[1]);
    if ((cal.plate.cols % 2) == (cal.plate.rows % 2))
      p.Fail("inner_corners", "must be one even and one odd count (else the board's 180 degree "
                              "turn looks the same and its origin is ambiguous)");
    cal.plate.square_m = p.Double("square_mm", 5.0, 200.0) / 1000.0;
    cal.plate.border_m = p.DoubleOr("border_mm", 20.0, 0.0, 200.0) / 1000.0;
    cal.plate.thickness_m = p.DoubleOr("thickness_mm", 3.0, 0.5, 50.0) / 1000.0;
    const std::vector<double> xy = p.Doubles("centre_m", 2, -5.0, 5.0);
    cal.plate.centre_xy = {xy[0], xy[1]};
    cal.plate.yaw_rad = p.Double("yaw_deg", -360.0, 360.0) * kDeg;
    p.RejectUnknown();
    CheckPlacement(p, cal.plate, s);
  }
  cal.poses = c.Int("poses", 3, 200);
  const std::vector<double> h = c.Doubles("view_height_m", 2, 0.2, 1.5);
  if (!(h[0] <= h[1])) c.Fail("view_height_m", "must be [min, max] with min <= max");
  cal.height_min_m = h[0];
  cal.height_max_m = h[1];
  cal.tilt_max_rad = c.DoubleOr("tilt_max_deg", 25.0, 0.0, 60.0) * kDeg;
  c.RejectUnknown();
}

void ReadErrorSection(const YamlReader& root, Scene& s) {
  if (!root.Has("errors")) {
    root.Touch("errors");
    return;
  }
  const YamlReader e = root.Map("errors");
  if (e.Has("hand_eye")) {
    const YamlReader h = e.Map("hand_eye");
    HandEyeErrorSpec& he = s.errors.hand_eye;
    he.enabled = h.Bool("enabled");
    he.translation_sigma_m = h.Double("translation_mm", 0.0, 50.0) / 1000.0;
    he.rotation_sigma_rad = h.Double("rotation_deg", 0.0, 10.0) * kDeg;
    h.RejectUnknown();
  }
  e.RejectUnknown();
}

}  // namespace kittwin::scene
