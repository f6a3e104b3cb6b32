// Outlines shared by the geometry tests (metres).
#pragma once

#include <cmath>

#include "geometry/polygon.h"

namespace kittwin::geometry::testing {

inline Ring Square(double cx, double cy, double side) {
  const double h = side / 2;
  return {{cx - h, cy - h}, {cx + h, cy - h}, {cx + h, cy + h}, {cx - h, cy + h}};
}

inline Ring Circle(double cx, double cy, double r, int n) {
  Ring ring;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    ring.emplace_back(cx + r * std::cos(a), cy + r * std::sin(a));
  }
  return ring;
}

// A gear: `teeth` rectangular-ish teeth between radii r_root and r_tip.
inline Ring Gear(double r_root, double r_tip, int teeth) {
  Ring ring;
  for (int k = 0; k < teeth; ++k) {
    const double a0 = 2 * M_PI * k / teeth;
    const double step = 2 * M_PI / teeth;
    for (double f : {0.0, 0.25})
      ring.emplace_back(r_root * std::cos(a0 + f * step), r_root * std::sin(a0 + f * step));
    for (double f : {0.3, 0.7})
      ring.emplace_back(r_tip * std::cos(a0 + f * step), r_tip * std::sin(a0 + f * step));
    ring.emplace_back(r_root * std::cos(a0 + 0.75 * step), r_root * std::sin(a0 + 0.75 * step));
  }
  return ring;
}

inline Ring Reversed(Ring r) { return Ring(r.rbegin(), r.rend()); }

// An L: legs a x t and b x t.
inline Ring LShape(double a, double b, double t) {
  return {{0, 0}, {a, 0}, {a, t}, {t, t}, {t, b}, {0, b}};
}

}  // namespace kittwin::geometry::testing
