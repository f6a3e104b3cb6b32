// Random layouts of a scene: each part resting upright on the table at a random x, y, yaw with
// its whole footprint inside parts_area and at least `margin` from every other footprint; the
// box at a random x, y, yaw (within box_area's yaw range) with its plate inside box_area.
// Randomness comes only from the Rng passed in. An impossible layout throws InputError.
#pragma once

#include <vector>

#include "common/pose.h"
#include "common/rng.h"
#include "scene/scene.h"

namespace kittwin::scene {

/// True poses of one iteration: X_WP[i] of part i (its frame on the table top), X_WB of the box
/// (its bottom face on the table top).
struct Layout {
  std::vector<Pose> X_WP;
  Pose X_WB = Pose::Identity();
};

struct LayoutOptions {
  double part_margin_m = 0.03;  // minimum gap between two parts' footprints
  int attempts_per_part = 400;  // rejection-sampling tries before restarting the layout
  int restarts = 50;            // whole-layout restarts before giving up (InputError)
};

/// Samples a layout: parts in decreasing footprint area, each by rejection sampling. Draws only
/// from `rng`. Throws InputError naming the scene file if the parts or the box cannot be placed.
Layout SampleLayout(const Scene& scene, Rng& rng);
Layout SampleLayout(const Scene& scene, Rng& rng, const LayoutOptions& options);

/// X_WH of the pocket that holds part `part` (X_WB * X_BH). Aborts if `part` has no pocket.
Pose PocketPoseInWorld(const Scene& scene, const Layout& layout, int part);

/// The index of the pocket that holds part `part` in scene.box.pockets, or -1.
int PocketOfPart(const Scene& scene, int part);

/// Checks a layout (used by tests and by bench to validate a given layout): every footprint in
/// parts_area, pairwise gaps >= margin_m, the plate in box_area and clear of every part. Returns
/// "" when fine, else the first violation.
std::string CheckLayout(const Scene& scene, const Layout& layout, double margin_m);

}  // namespace kittwin::scene
