// Scoring of one attempt against the simulator's truth, the paper's way: the part counts as placed
// only if it is in its own pocket with every footprint corner inside the pocket outline and below
// the box top. Failure causes in order: broken, planner, mismatch, grasp_lost (not in the pocket
// region at all), angle (would not fit at its final yaw even centred), position, other.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "bench/attempt_record.h"
#include "common/pose.h"
#include "physics/world.h"
#include "scene/scene.h"

namespace kittwin::bench {

struct PocketScore {
  bool fully_inside = false;
  double position_error_m = 0;  // part origin vs where a seated part sits (X_WH * X_HP), xy
  double angle_error_rad = 0;   // yaw relative to the seated pose, the nearest of the outline's
                                // symmetric turns: |.| <= pi / order (SymmetryOrderOf); 0 if round
  bool fits_at_this_yaw = false;  // centred at the seated position, would every corner be inside?
  double height_in_pocket_m = 0;  // part bottom relative to the box top (< 0: in the pocket)
};

/// The order of the part's rotational symmetry: its footprint's SymmetryOrder (part_features.h;
/// 0 = any turn fits, as for a part declared rotationally_symmetric; 1 = none). Costs up to 64
/// turns of the outline: compute it once a part.
int SymmetryOrderOf(const scene::PartSpec& part);

/// `X_WP` the part's true pose, `X_WH` its pocket's, `pocket` the pocket spec, `symmetry_order`
/// the part's SymmetryOrderOf. A corner counts as inside when it is within `tolerance_m` of the
/// outline too: the physics world lets bodies overlap by up to its collision margin
/// (physics.margin_m, 0.5 mm), so a part seated against a pocket wall can read that much beyond
/// the exact outline. The fit test turns the outline itself, so it needs no symmetry order.
PocketScore ScoreInPocket(const scene::PartSpec& part, const Pose& X_WP,
                          const scene::Pocket& pocket, const Pose& X_WH, double tolerance_m,
                          int symmetry_order);

/// The placed rule alone (ScoreInPocket(...).fully_inside): every footprint corner inside the
/// pocket outline, within `tolerance_m`, and not above the box top (z in H <= 0).
bool FullyInPocket(const scene::PartSpec& part, const Pose& X_WP, const scene::Pocket& pocket,
                   const Pose& X_WH, double tolerance_m = 0.0);

/// What the task said (its AttemptStatus name: placed, no_hole, not_seen, planner, grasp_lost,
/// arm_stopped) + whether the hole was the right one + truth -> cause. A part that ends fully in
/// its own pocket is a success whatever the task reported.
FailureCause ClassifyAttempt(bool match_correct, const std::string& task_status,
                             const PocketScore& score);

/// What no part of the cell can do physically (docs/benchmark.md, "physics faults"). Nothing but
/// the robot and gravity move a part: it is never faster than the robot's fastest point plus a
/// fall from the transit height, and solid bodies do not sink into each other beyond the contact
/// solver's working depth (impacts 0.2-2.4 mm, squeezed grasps under 3 mm).
struct PhysicsBounds {
  double max_part_speed_m_s = 0;
  double max_penetration_m = 0;
};
PhysicsBounds DefaultPhysicsBounds();

/// Fills the record's physics watch (peak_part_speed_m_s, peak_penetration_m, physics_fault,
/// physics_fault_note) from every part's watch over the attempt: (name, watch) per part present.
void JudgePhysics(const std::vector<std::pair<std::string, physics::PartWatch>>& parts,
                  const PhysicsBounds& bounds, AttemptRecord* record);

}  // namespace kittwin::bench
