#include "bench/part_families.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/error.h"
#include "geometry/polygon_ops.h"

namespace kittwin::bench {
namespace {

using geometry::Polygon;
using geometry::Ring;

std::string Fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char s[200];
  std::snprintf(s, sizeof s, f, a, b, c, d);
  return s;
}

double Height(Rng& rng, double lo = 15.0, double hi = 40.0) { return rng.Uniform(lo, hi); }

// A circle of radius r about c, n points, counter-clockwise (clockwise when `hole`).
Ring Circle(double r, int n, Eigen::Vector2d c = Eigen::Vector2d::Zero(), bool hole = false) {
  Ring out;
  for (int i = 0; i < n; ++i) {
    const double a = (hole ? -1 : 1) * 2 * M_PI * i / n;
    out.push_back(c + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return out;
}

// A w x h rectangle centred at the origin with corner radius r (0: sharp), counter-clockwise.
Ring RoundedRect(double w, double h, double r) {
  r = std::min({r, w / 2 - 0.01, h / 2 - 0.01});
  if (r < 0.5) return {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}};
  Ring out;
  const Eigen::Vector2d centres[4] = {
      {w / 2 - r, -h / 2 + r}, {w / 2 - r, h / 2 - r}, {-w / 2 + r, h / 2 - r}, {-w / 2 + r, -h / 2 + r}};
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i <= 6; ++i) {
      const double a = -M_PI / 2 + k * M_PI / 2 + (M_PI / 2) * i / 6;
      out.push_back(centres[k] + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
  }
  return out;
}

// convex: a convex polygon of 5-9 corners on an ellipse-like spread (30-100 mm), or a rounded
// rectangle 30-100 x 25-80 mm with 2-10 mm corners.
DrawnShape Convex(Rng& rng) {
  DrawnShape s;
  s.height_mm = Height(rng);
  if (rng.Uniform(0, 1) < 0.5) {
    const double w = rng.Uniform(30, 100), h = rng.Uniform(25, std::min(w, 80.0));
    const double r = rng.Uniform(2, 10);
    s.outline_mm.outer = RoundedRect(w, h, r);
    s.description = Fmt("rounded rectangle %.0f x %.0f mm, corners r %.1f mm", w, h, r);
    return s;
  }
  const int n = static_cast<int>(rng.UniformInt(5, 9));
  const double a = rng.Uniform(15, 50), b = rng.Uniform(12.5, std::min(a, 40.0));
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * (i + rng.Uniform(-0.3, 0.3)) / n;
    pts.emplace_back(a * std::cos(t), b * std::sin(t));
  }
  s.outline_mm.outer = geometry::ConvexHull(pts);
  s.description = Fmt("convex polygon, %.0f corners drawn on a %.0f x %.0f mm ellipse", n, 2 * a, 2 * b);
  return s;
}


// The widest a part may be across its principal axis for this hand, less 1 mm (the family's
// draws stay inside; the check has the last word).
double MaxMinor(const PartLimits& l) { return l.hand_opening_m * 1000 - l.hand_margin_m * 1000 - 1; }

// gear: 8-24 trapezoidal teeth (or a sprocket's round seats between pointed teeth), tip diameter
// 45-100 mm with a tip pitch of at least 12 mm, teeth 3.5-7 mm deep, a bore of 8-16 mm in half.
DrawnShape Gear(const PartLimits& l, Rng& rng) {
  DrawnShape s;
  s.height_mm = Height(rng);
  const int z = static_cast<int>(rng.UniformInt(8, 24));
  const double d_hi = std::min(100.0, MaxMinor(l));
  const double d = rng.Uniform(std::min(d_hi, std::max(45.0, 12.0 * z / M_PI)), d_hi);
  const double depth = rng.Uniform(3.5, 7.0), ro = d / 2, ri = ro - depth;
  const bool sprocket = rng.Uniform(0, 1) < 0.4;
  const double pitch = 2 * M_PI / z;
  Ring& out = s.outline_mm.outer;
  for (int k = 0; k < z; ++k) {
    const double a0 = k * pitch;
    auto at = [&](double r, double f) {
      out.push_back(r * Eigen::Vector2d(std::cos(a0 + f * pitch), std::sin(a0 + f * pitch)));
    };
    if (sprocket) {  // flat-topped tooth, then a round seat between teeth
      at(ro, 0.0), at(ro, 0.25);
      for (int i = 1; i < 6; ++i) {
        const double t = 0.4 + 0.6 * i / 6;
        at(ri + depth * 0.9 * std::pow(std::abs(2 * (t - 0.7) / 0.6), 2), t);
      }
    } else {
      at(ri, 0.0), at(ro, 0.15), at(ro, 0.5), at(ri, 0.65);
    }
  }
  std::string bore = "";
  if (rng.Uniform(0, 1) < 0.5) {
    const double b = rng.Uniform(8, std::min(16.0, ri - 10));
    s.outline_mm.holes.push_back(Circle(b / 2, 24, Eigen::Vector2d::Zero(), true));
    bore = Fmt(", %.0f mm bore", b);
  }
  s.description = Fmt(sprocket ? "sprocket: %.0f teeth, tip diameter %.0f mm, %.1f mm deep"
                               : "gear: %.0f trapezoidal teeth, tip diameter %.0f mm, %.1f mm deep",
                      z, d, depth) + bore;
  return s;
}

// Rectangles (x0, y0, x1, y1) joined into one outline.
Ring UnionOf(const std::vector<Eigen::Vector4d>& rects) {
  std::vector<Polygon> ps;
  for (const Eigen::Vector4d& r : rects)
    ps.push_back(Polygon{{{r[0], r[1]}, {r[2], r[1]}, {r[2], r[3]}, {r[0], r[3]}}, {}});
  const std::vector<Polygon> u = geometry::Union(ps);
  return u.empty() ? Ring{} : u[0].outer;
}

// letter: L, T, U, H, E or a cross of 15-28 mm strokes, 40-100 mm wide, 35-90 mm high (the
// narrower side within the hand), gaps between strokes at least 12 mm.
DrawnShape Letter(const PartLimits& l, Rng& rng) {
  static const char* kinds[] = {"L", "T", "U", "H", "E", "cross"};
  DrawnShape s;
  s.height_mm = Height(rng);
  const int kind = static_cast<int>(rng.UniformInt(0, 5));
  const double a = rng.Uniform(40, 100);
  const double b = rng.Uniform(35, std::min({90.0, a, MaxMinor(l)}));
  // U and H keep a 12 mm gap between their uprights; E needs room for three strokes.
  const double t = std::min(rng.Uniform(15, 28), kind == 2 || kind == 3 ? (a - 12) / 2 : 100.0);
  std::vector<Eigen::Vector4d> r;
  switch (kind) {
    case 0: r = {{0, 0, a, t}, {0, 0, t, b}}; break;
    case 1: r = {{0, b - t, a, b}, {a / 2 - t / 2, 0, a / 2 + t / 2, b}}; break;
    case 2: r = {{0, 0, a, t}, {0, 0, t, b}, {a - t, 0, a, b}}; break;
    case 3: r = {{0, 0, t, b}, {a - t, 0, a, b}, {0, b / 2 - t / 2, a, b / 2 + t / 2}}; break;
    case 4: {
      const double e = std::max(15.0, std::min(t, (b - 24) / 3));  // strokes, two 12 mm gaps
      r = {{0, 0, e, b}, {0, 0, a, e}, {0, b / 2 - e / 2, a * 0.8, b / 2 + e / 2}, {0, b - e, a, b}};
      break;
    }
    default: r = {{0, b / 2 - t / 2, a, b / 2 + t / 2}, {a / 2 - t / 2, 0, a / 2 + t / 2, b}};
  }
  s.outline_mm.outer = UnionOf(r);
  s.description = std::string("letter ") + kinds[kind] +
                  Fmt(": %.0f x %.0f mm, strokes %.1f mm", a, b, t);
  return s;
}

// A stadium (slot) of length len (centres apart) and width w about c at angle a, clockwise for
// a hole.
Ring Slot(double len, double w, Eigen::Vector2d c, double a, bool hole) {
  Ring out;
  const Eigen::Vector2d u(std::cos(a), std::sin(a));
  for (int end = 0; end < 2; ++end) {
    const Eigen::Vector2d e = c + (end ? -0.5 : 0.5) * len * u;
    for (int i = 0; i <= 8; ++i) {
      const double t = a - M_PI / 2 + end * M_PI + M_PI * i / 8;
      out.push_back(e + 0.5 * w * Eigen::Vector2d(std::cos(t), std::sin(t)));
    }
  }
  if (hole) std::reverse(out.begin(), out.end());
  return out;
}

// holed: a plate (rounded rectangle 40-100 x 35-80 mm, or a hexagon 45-90 mm across corners)
// with 1-4 through holes: circles 6-18 mm, or a slot 6-10 mm wide, webs of at least 6 mm.
DrawnShape Holed(const PartLimits& l, Rng& rng) {
  DrawnShape s;
  s.height_mm = Height(rng);
  Polygon base;
  std::string what;
  if (rng.Uniform(0, 1) < 0.6) {
    const double w = rng.Uniform(40, 100), h = rng.Uniform(35, std::min({80.0, w, MaxMinor(l)}));
    base.outer = RoundedRect(w, h, rng.Uniform(2, 8));
    what = Fmt("plate %.0f x %.0f mm", w, h);
  } else {
    const double d = rng.Uniform(45, std::min(90.0, MaxMinor(l) / std::cos(M_PI / 6)));
    base.outer = Circle(d / 2, 6);
    what = Fmt("hexagon %.0f mm across corners", d);
  }
  const int want = static_cast<int>(rng.UniformInt(1, 4));
  const double web = 6.0;
  std::vector<std::pair<Eigen::Vector2d, double>> placed;  // centre, radius of a bounding circle
  const Eigen::AlignedBox2d b = geometry::Bounds(base);
  for (int tries = 0; tries < 60 && static_cast<int>(placed.size()) < want; ++tries) {
    const bool slot = rng.Uniform(0, 1) < 0.25;
    const double w = slot ? rng.Uniform(6, 10) : rng.Uniform(6, 18);
    const double len = slot ? rng.Uniform(8, 25) : 0.0, ang = rng.Uniform(0, M_PI);
    const double r = 0.5 * (w + len);
    const Eigen::Vector2d c(rng.Uniform(b.min().x(), b.max().x()), rng.Uniform(b.min().y(), b.max().y()));
    if (!geometry::Contains(base, c) || geometry::DistanceToBoundary(base, c) < r + web) continue;
    bool clear = true;
    for (const auto& [pc, pr] : placed) clear = clear && (pc - c).norm() >= pr + r + web;
    if (!clear) continue;
    placed.push_back({c, r});
    base.holes.push_back(slot ? Slot(len, w, c, ang, true) : Circle(w / 2, 24, c, true));
  }
  s.outline_mm = base;
  s.description = what + Fmt(" with %.0f through holes", static_cast<double>(placed.size()));
  return s;
}

// near_symmetric: a disc of 40-90 mm with one key notch (4-9 mm wide, 2.5-6 mm deep) or one
// flat (1.5-4 mm deep), or a 5-8-gon of 40-90 mm whose corners are off by 1-4 % in radius and
// up to 2 degrees in angle.
DrawnShape NearSymmetric(const PartLimits& l, Rng& rng) {
  DrawnShape s;
  s.height_mm = Height(rng);
  const double d = rng.Uniform(40, std::min(90.0, MaxMinor(l))), r = d / 2;
  if (rng.Uniform(0, 1) < 0.5) {
    const int n = static_cast<int>(rng.UniformInt(5, 8));
    const double off = rng.Uniform(0.01, 0.04);
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n + rng.Uniform(-2, 2) * M_PI / 180;
      s.outline_mm.outer.push_back(r * (1 + rng.Uniform(-off, off)) *
                                   Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    s.description = Fmt("irregular %.0f-gon, %.0f mm across corners, corners off by up to %.1f %%",
                        n, d, off * 100);
    return s;
  }
  const Polygon disc{Circle(r, 72), {}};
  Polygon cut;
  if (rng.Uniform(0, 1) < 0.6) {
    const double w = rng.Uniform(4, 9), depth = rng.Uniform(2.5, 6);
    cut.outer = {{r - depth, -w / 2}, {r + 5, -w / 2}, {r + 5, w / 2}, {r - depth, w / 2}};
    s.description = Fmt("keyed disc %.0f mm, key notch %.1f mm wide, %.1f mm deep", d, w, depth);
  } else {
    const double depth = rng.Uniform(1.5, 4);
    cut.outer = {{r - depth, -r - 5}, {r + 5, -r - 5}, {r + 5, r + 5}, {r - depth, r + 5}};
    s.description = Fmt("disc %.0f mm with one flat %.1f mm deep", d, depth);
  }
  s.outline_mm = geometry::Difference({disc}, {cut}).at(0);
  return s;
}

// thin: a strip 20-30 mm across its long axis and 50-110 mm long: a bar (corners r 1-5 mm), a
// stadium, or a dog bone (ends 24-30 mm, the neck 20 mm or more, 4+ mm narrower).
DrawnShape Thin(Rng& rng) {
  DrawnShape s;
  s.height_mm = Height(rng, 15, 30);
  const double len = rng.Uniform(50, 110);
  const double u = rng.Uniform(0, 1);
  if (u < 0.4) {
    const double w = rng.Uniform(20, 30);
    s.outline_mm.outer = RoundedRect(len, w, rng.Uniform(1, 5));
    s.description = Fmt("bar %.0f x %.1f mm", len, w);
  } else if (u < 0.7) {
    const double w = rng.Uniform(20, 30);
    s.outline_mm.outer = Slot(len - w, w, Eigen::Vector2d::Zero(), 0.0, false);
    s.description = Fmt("stadium %.0f x %.1f mm", len, w);
  } else {
    const double w = rng.Uniform(24, 30), neck = rng.Uniform(20, w - 4), end = rng.Uniform(12, 20);
    s.outline_mm.outer = UnionOf({{-len / 2, -w / 2, -len / 2 + end, w / 2},
                                  {len / 2 - end, -w / 2, len / 2, w / 2},
                                  {-len / 2, -neck / 2, len / 2, neck / 2}});
    s.description = Fmt("dog bone %.0f mm long, ends %.1f mm, neck %.1f mm", len, w, neck);
  }
  return s;
}

// near_duplicate: a pair of the same area and height whose Hu moments nearly tie: a rounded
// rectangle (40-90 x 30-70 mm) and its twin 1-3 % longer and as much narrower with other
// corners, or a convex polygon and its twin with every corner moved 0.7-1.5 mm; the twin is scaled
// to the first one's area.
std::vector<DrawnShape> NearDuplicate(const PartLimits& l, Rng& rng) {
  DrawnShape a, b;
  a.height_mm = b.height_mm = Height(rng);
  if (rng.Uniform(0, 1) < 0.5) {
    const double w = rng.Uniform(40, 90), h = rng.Uniform(30, std::min({70.0, w, MaxMinor(l) - 5}));
    const double e = rng.Uniform(0.01, 0.03);
    a.outline_mm.outer = RoundedRect(w, h, rng.Uniform(2, 8));
    b.outline_mm.outer = RoundedRect(w * (1 + e), h / (1 + e), rng.Uniform(2, 8));
    a.description = Fmt("rounded rectangle %.1f x %.1f mm", w, h);
    b.description = Fmt("its near duplicate: %.1f x %.1f mm, the same area", w * (1 + e), h / (1 + e));
  } else {
    a = Convex(rng);
    a.height_mm = b.height_mm;
    const double m = rng.Uniform(0.7, 1.5);
    std::vector<Eigen::Vector2d> pts;
    for (const Eigen::Vector2d& p : a.outline_mm.outer) {
      const double t = rng.Uniform(0, 2 * M_PI);
      pts.push_back(p + m * Eigen::Vector2d(std::cos(t), std::sin(t)));
    }
    b.outline_mm.outer = geometry::ConvexHull(pts);
    b.description = Fmt("its near duplicate: every corner moved %.1f mm, the same area", m);
  }
  const double k = std::sqrt(geometry::Area(a.outline_mm) / geometry::Area(b.outline_mm));
  for (Eigen::Vector2d& p : b.outline_mm.outer) p *= k;
  return {a, b};
}

}  // namespace

const std::vector<std::string>& FamilyNames() {
  static const std::vector<std::string> names = {"convex", "gear",  "letter",        "holed",
                                                  "near_symmetric", "thin", "near_duplicate"};
  return names;
}

std::vector<DrawnShape> DrawFamily(const std::string& family, const PartLimits& l, Rng& rng) {
  if (family == "convex") return {Convex(rng)};
  if (family == "gear") return {Gear(l, rng)};
  if (family == "letter") return {Letter(l, rng)};
  if (family == "holed") return {Holed(l, rng)};
  if (family == "near_symmetric") return {NearSymmetric(l, rng)};
  if (family == "thin") return {Thin(rng)};
  if (family == "near_duplicate") return NearDuplicate(l, rng);
  throw InputError("option --family: value '" + family + "' is not a family");
}

}  // namespace kittwin::bench
