#include "bench/scoring.h"

#include <cmath>
#include <sstream>

#include "bench/part_features.h"
#include "geometry/polygon_ops.h"

namespace kittwin::bench {

bool FullyInPocket(const scene::PartSpec& part, const Pose& X_WP, const scene::Pocket& pocket,
                   const Pose& X_WH, double tolerance_m) {
  const Pose X_HP = X_WH.inverse() * X_WP;
  bool inside = true;
  for (const Eigen::Vector2d& c : part.footprint.outer) {
    const Eigen::Vector3d p_H = X_HP * Eigen::Vector3d(c.x(), c.y(), 0.0);
    const bool in_outline = geometry::Contains(pocket.outline, p_H.head<2>()) ||
                            geometry::DistanceToBoundary(pocket.outline, p_H.head<2>()) <= tolerance_m;
    if (!in_outline || p_H.z() > 0.0) inside = false;
  }
  return inside;
}

int SymmetryOrderOf(const scene::PartSpec& part) {
  if (part.rotationally_symmetric) return 0;
  return SymmetryOrder(part.footprint);
}

PocketScore ScoreInPocket(const scene::PartSpec& part, const Pose& X_WP,
                          const scene::Pocket& pocket, const Pose& X_WH, double tolerance_m,
                          int symmetry_order) {
  PocketScore s;
  const Pose X_HP = X_WH.inverse() * X_WP;  // actual
  s.fully_inside = FullyInPocket(part, X_WP, pocket, X_WH, tolerance_m);
  s.height_in_pocket_m = X_HP.translation().z();
  const Pose ideal = pocket.X_HP;
  s.position_error_m = (X_HP.translation().head<2>() - ideal.translation().head<2>()).norm();
  const double yaw = std::remainder(Yaw(X_HP.linear()) - Yaw(ideal.linear()), 2 * M_PI);
  s.angle_error_rad = geometry::AngleModuloSymmetry(yaw, symmetry_order);
  // The same yaw, centred where a seated part sits.
  const Eigen::Rotation2Dd R(Yaw(ideal.linear()) + yaw);
  bool fits = true;
  for (const Eigen::Vector2d& c : part.footprint.outer) {
    if (!geometry::Contains(pocket.outline, ideal.translation().head<2>() + R * c)) fits = false;
  }
  s.fits_at_this_yaw = fits;
  return s;
}

FailureCause ClassifyAttempt(bool match_correct, const std::string& task_status,
                             const PocketScore& score) {
  if (match_correct && score.fully_inside) return FailureCause::kNone;
  if (task_status == "planner") return FailureCause::kPlanner;
  if (!match_correct) return FailureCause::kMismatch;
  if (task_status == "grasp_lost") return FailureCause::kGraspLost;
  if (task_status != "placed") return FailureCause::kOther;
  // Released, but nowhere near its pocket: it was lost on the way.
  if (score.position_error_m > 0.02) return FailureCause::kGraspLost;
  if (!score.fits_at_this_yaw) return FailureCause::kAngle;
  return FailureCause::kPosition;
}

// Speed: the UR10's published tool speed is 1 m/s (typical), but its joint maxima (120 and 180
// deg/s) under the scenes' planning cap of 2 rad/s move a fingertip at up to 2.3 m/s (measured
// over iteration 16 of tests/scenes/other_parts.yaml, seed 11, 2026-12-21), and a part that
// falls from the 0.30 m transit height (moves.h) lands at 2.5 m/s: 2.3 + 2.5 < 5 m/s. Depth: the
// world's impacts sink parts 0.2-2.4 mm, a squeeze between fingers and table under 3 mm.
PhysicsBounds DefaultPhysicsBounds() {
  PhysicsBounds b;
  b.max_part_speed_m_s = 5.0;
  b.max_penetration_m = 0.005;
  return b;
}

void JudgePhysics(const std::vector<std::pair<std::string, physics::PartWatch>>& parts,
                  const PhysicsBounds& bounds, AttemptRecord* r) {
  std::ostringstream note;
  note.precision(3);
  for (const auto& [name, w] : parts) {
    r->peak_part_speed_m_s = std::max(r->peak_part_speed_m_s, w.max_speed_m_s);
    r->peak_penetration_m = std::max(r->peak_penetration_m, w.max_penetration_m);
    const bool fast = w.max_speed_m_s > bounds.max_part_speed_m_s;
    const bool deep = w.max_penetration_m > bounds.max_penetration_m;
    if (!fast && !deep) continue;
    if (r->physics_fault) note << "; ";
    r->physics_fault = true;
    note << name;
    if (fast) note << " at " << w.max_speed_m_s << " m/s at t = " << w.max_speed_t_s << " s";
    if (fast && deep) note << ",";
    if (deep) {
      note << " " << w.max_penetration_m * 1e3 << " mm into " << w.deepest_into << " at t = "
           << w.max_penetration_t_s << " s";
    }
  }
  r->physics_fault_note = note.str();
}

}  // namespace kittwin::bench
