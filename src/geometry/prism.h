// A right prism over a convex outline: the building block of exact collision shapes. A part is
// the union of the prisms of its footprint's convex pieces; the kitting box is a static union of
// prisms (slab, walls, one prism per pocket edge). Metres, in the owner's frame, z up.
#pragma once

#include "geometry/polygon.h"

namespace kittwin::geometry {

struct ConvexPrism {
  Ring outline;  // convex, counter-clockwise
  double z_min = 0.0;
  double z_max = 0.0;
};

}  // namespace kittwin::geometry
