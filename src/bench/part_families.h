// Internal to kittwin_bench (the part generator): the shape families, each drawing outlines in
// millimetres from an Rng within its documented ranges (docs/benchmark.md, "Generated part
// sets"). A draw is not checked here; GeneratePartSet checks and refuses.
#pragma once

#include <string>
#include <vector>

#include "bench/part_generator.h"
#include "common/rng.h"
#include "geometry/polygon.h"

namespace kittwin::bench {

/// One drawn part: outline (mm, any orientation, holes inside), height (mm), description.
struct DrawnShape {
  geometry::Polygon outline_mm;
  double height_mm = 0.0;
  std::string description;
};

/// convex, gear, letter, holed, near_symmetric, thin, near_duplicate.
const std::vector<std::string>& FamilyNames();

/// One draw of `family` (a known name): one shape, or two for near_duplicate (a pair).
std::vector<DrawnShape> DrawFamily(const std::string& family, const PartLimits& limits, Rng& rng);

}  // namespace kittwin::bench
