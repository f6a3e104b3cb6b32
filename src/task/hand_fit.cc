#include "task/hand_fit.h"

#include <algorithm>
#include <cmath>

namespace kittwin::task {

PadLayout PadLayoutOf(const robot::FingerPads& basic, const robot::FingerPads& pinch_open) {
  PadLayout l;
  l.bc_centre_span_m = std::abs(basic.b.centre().y() - basic.c.centre().y());
  l.pinch_opening_m =
      std::max(0.0, pinch_open.a.lo.x() - std::max(pinch_open.b.hi.x(), pinch_open.c.hi.x()));
  return l;
}

bool PinchFor(const PadLayout& pads, double width_across_m, double length_along_m) {
  if (length_along_m >= pads.bc_centre_span_m) return false;  // B and C both bear on it
  return width_across_m < pads.pinch_opening_m;
}

double RaisedGraspHold(const robot::FingerPads& pads) {
  return 0.5 * (pads.a.hi.z() - pads.a.lo.z());
}

}  // namespace kittwin::task
