// The kitting-box generator: a plate with one pocket per part, each pocket the part's footprint
// offset outward by clearance/2, depth = depth_fraction x part height, laid out by row packing
// with >= wall_m between pockets and to the rim. Works for any set of outlines. Metres, frame B
// (plate centre, bottom face, z up). The gap between a part and its pocket wall is clearance/2
// within [-(arc + simplify tolerance), +simplify tolerance]. Throws InputError for bad options.
#pragma once

#include <vector>

#include "scene/scene.h"

namespace kittwin::scene {

struct BoxOptions {
  double clearance_m = 0.0045;         // total gap, 2.25 mm each side
  double depth_fraction = 0.55;        // pocket depth / part height, in (0, 1)
  double wall_m = 0.012;               // walls between pockets and to the rim
  double floor_m = 0.008;              // material under the deepest pocket
  double arc_tolerance_m = 5e-5;       // pocket corner arcs: chord error (gap shrinks <= this)
  double simplify_tolerance_m = 5e-5;  // then Douglas-Peucker (gap changes <= this, both ways)
  double tile_m = 0.0;        // > 0: cut the prisms around pockets into tiles this size (locality)
  bool align_pockets = true;  // turn each pocket to its minimum-area bounding rectangle
};

/// Generates the box for `parts` (pocket i holds part i). Fills every BoxSpec field.
BoxSpec MakeKittingBox(const std::vector<PartSpec>& parts, const BoxOptions& options);

}  // namespace kittwin::scene
