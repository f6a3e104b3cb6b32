#include "synthetic_scene.h"

#include <algorithm>
#include <functional>
#include <cmath>
#include <limits>
#include <numeric>
#include <polyclipping/clipper.hpp>

namespace kittwin::vision::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool InsideRing(const Ring& r, double x, double y) {
  bool in = false;
  for (size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
    const auto& a = r[i];
    const auto& b = r[j];
    if ((a.y() > y) != (b.y() > y) && x < (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()) + a.x()) {
      in = !in;
    }
  }
  return in;
}

struct Box2 {
  double x0, y0, x1, y1;
};

struct PreparedPrism {
  const Prism* p;
  Box2 box;
};

bool InsidePrism(const Prism& p, double x, double y) {
  if (!InsideRing(p.outer, x, y)) return false;
  for (const auto& h : p.holes)
    if (InsideRing(h, x, y)) return false;
  return true;
}

// First hit along o + t d for t in (tmin, tmax); returns t or inf.
double FirstHit(const std::vector<PreparedPrism>& prisms, double ground_z, const Eigen::Vector3d& o,
                const Eigen::Vector3d& d, double tmin, double tmax) {
  double best = kInf;
  if (std::abs(d.z()) > 1e-12) {
    const double tg = (ground_z - o.z()) / d.z();
    if (tg > tmin && tg < tmax) best = tg;
  }
  for (const auto& pp : prisms) {
    const Prism& p = *pp.p;
    // Parameter range where the ray is between z0 and z1.
    double ta = -kInf, tb = kInf;
    if (std::abs(d.z()) > 1e-12) {
      ta = (p.z1 - o.z()) / d.z();
      tb = (p.z0 - o.z()) / d.z();
      if (ta > tb) std::swap(ta, tb);
    } else if (o.z() < p.z0 || o.z() > p.z1) {
      continue;
    }
    ta = std::max(ta, tmin);
    tb = std::min(tb, std::min(tmax, best));
    if (ta >= tb) continue;
    const double xa = o.x() + ta * d.x(), xb = o.x() + tb * d.x();
    const double ya = o.y() + ta * d.y(), yb = o.y() + tb * d.y();
    if (std::max(xa, xb) < pp.box.x0 || std::min(xa, xb) > pp.box.x1 ||
        std::max(ya, yb) < pp.box.y0 || std::min(ya, yb) > pp.box.y1) {
      continue;
    }
    // Entering through the top (downward ray) or bottom (upward ray) face?
    if (std::abs(d.z()) > 1e-12) {
      const double te = ((d.z() < 0 ? p.z1 : p.z0) - o.z()) / d.z();
      if (te >= tmin && te < best && InsidePrism(p, o.x() + te * d.x(), o.y() + te * d.y())) {
        best = te;
        continue;
      }
    }
    // Walls: the xy segment crosses an edge.
    auto walls = [&](const Ring& r) {
      for (size_t i = 0, n = r.size(); i < n; ++i) {
        const Eigen::Vector2d a = r[i], b = r[(i + 1) % n];
        const Eigen::Vector2d s(xb - xa, yb - ya), e = b - a;
        const double den = s.x() * e.y() - s.y() * e.x();
        if (std::abs(den) < 1e-15) continue;
        const Eigen::Vector2d w(a.x() - xa, a.y() - ya);
        const double u = (w.x() * e.y() - w.y() * e.x()) / den;  // along the ray segment
        const double v = (w.x() * s.y() - w.y() * s.x()) / den;  // along the edge
        if (u < 0 || u > 1 || v < 0 || v > 1) continue;
        const double t = ta + u * (tb - ta);
        if (t > tmin && t < best) best = t;
      }
    };
    walls(p.outer);
    for (const auto& h : p.holes) walls(h);
  }
  return best;
}

}  // namespace

CameraIntrinsics DefaultIntrinsics() {
  CameraIntrinsics K;
  K.width = 640;
  K.height = 480;
  K.fx = 0.5 * K.width / std::tan(0.5 * 57.5 * M_PI / 180);
  K.fy = 0.5 * K.height / std::tan(0.5 * 45.0 * M_PI / 180);
  K.cx = (K.width - 1) / 2.0;
  K.cy = (K.height - 1) / 2.0;
  return K;
}

Pose LookDown(double x, double y, double z, double yaw, double tilt) {
  Eigen::Matrix3d R;
  // Columns: camera x, y, z in W. Looking down: z_C = -z_W, x_C = x_W, y_C = -y_W.
  R << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Pose X = Pose::Identity();
  X.linear() = Rz * R * Rx;
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

PosedFrame Render(const Scene& scene, const Pose& X_WC, const NoiseOptions& noise, Rng& rng,
                  const CameraIntrinsics& K) {
  std::vector<PreparedPrism> prisms;
  for (const auto& p : scene.prisms) {
    Box2 b{kInf, kInf, -kInf, -kInf};
    for (const auto& v : p.outer) {
      b.x0 = std::min(b.x0, v.x());
      b.y0 = std::min(b.y0, v.y());
      b.x1 = std::max(b.x1, v.x());
      b.y1 = std::max(b.y1, v.y());
    }
    prisms.push_back({&p, b});
  }
  PosedFrame f;
  f.X_WC = X_WC;
  f.frame.K = K;
  f.frame.depth_mm.assign(static_cast<size_t>(K.width) * K.height, 0);
  const Eigen::Vector3d o = X_WC.translation();
  const Eigen::Vector3d projector = X_WC * Eigen::Vector3d(0.075, 0, 0);
  const Eigen::Matrix3d R = X_WC.linear();
  for (int v = 0; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d ray_C((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
      const Eigen::Vector3d d = R * ray_C;  // t = camera z depth
      const double t = FirstHit(prisms, scene.ground_z, o, d, 1e-6, 100.0);
      if (!std::isfinite(t)) continue;
      double z = t;
      if (noise.enabled) {
        if (z < noise.min_range_m || z > noise.max_range_m) continue;
        if (noise.shadows) {
          const Eigen::Vector3d p = o + t * d;
          const Eigen::Vector3d q = projector - p;
          const double len = q.norm();
          const double th = FirstHit(prisms, scene.ground_z - 1, p, q / len, 1e-4, len);
          if (std::isfinite(th)) continue;
        }
        const double sigma = 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);
        z += rng.Normal(0, sigma * noise.sigma_scale);
      }
      const double mm = std::round(z * 1000);
      if (mm > 0 && mm < 65535) f.frame.depth_mm[static_cast<size_t>(v) * K.width + u] =
          static_cast<uint16_t>(mm);
    }
  }
  if (noise.enabled && noise.dropout_rate > 0) {
    const int n = static_cast<int>(noise.dropout_rate * K.width * K.height);
    for (int i = 0; i < n; ++i) {
      const int cu = static_cast<int>(rng.UniformInt(0, K.width - 1));
      const int cv = static_cast<int>(rng.UniformInt(0, K.height - 1));
      const int r = static_cast<int>(rng.UniformInt(0, 2));
      for (int dv = -r; dv <= r; ++dv)
        for (int du = -r; du <= r; ++du) {
          const int uu = cu + du, vv = cv + dv;
          if (uu >= 0 && vv >= 0 && uu < K.width && vv < K.height)
            f.frame.depth_mm[static_cast<size_t>(vv) * K.width + uu] = 0;
        }
    }
  }
  return f;
}

Ring Transform(const Ring& r, double x, double y, double yaw) {
  Ring out;
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (const auto& p : r) out.emplace_back(x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y());
  return out;
}

double Area(const Ring& r) {
  double a = 0;
  for (size_t i = 0, n = r.size(); i < n; ++i)
    a += r[i].x() * r[(i + 1) % n].y() - r[(i + 1) % n].x() * r[i].y();
  return a / 2;
}

Eigen::Vector2d Centroid(const Ring& r) {
  double a = 0, cx = 0, cy = 0;
  for (size_t i = 0, n = r.size(); i < n; ++i) {
    const auto& p = r[i];
    const auto& q = r[(i + 1) % n];
    const double c = p.x() * q.y() - q.x() * p.y();
    a += c;
    cx += (p.x() + q.x()) * c;
    cy += (p.y() + q.y()) * c;
  }
  return {cx / (3 * a), cy / (3 * a)};
}

Ring Offset(const Ring& r, double delta) {
  constexpr double kScale = 1e6;
  ClipperLib::Path path;
  for (const auto& p : r)
    path.emplace_back(static_cast<ClipperLib::cInt>(std::llround(p.x() * kScale)),
                      static_cast<ClipperLib::cInt>(std::llround(p.y() * kScale)));
  ClipperLib::ClipperOffset co(2.0, 0.0002 * kScale);
  co.AddPath(path, ClipperLib::jtRound, ClipperLib::etClosedPolygon);
  ClipperLib::Paths sol;
  co.Execute(sol, delta * kScale);
  Ring out;
  if (sol.empty()) return out;
  size_t best = 0;
  for (size_t i = 1; i < sol.size(); ++i)
    if (std::abs(ClipperLib::Area(sol[i])) > std::abs(ClipperLib::Area(sol[best]))) best = i;
  for (const auto& p : sol[best]) out.emplace_back(p.X / kScale, p.Y / kScale);
  if (Area(out) < 0) std::reverse(out.begin(), out.end());
  return out;
}

namespace {

Ring Centred(Ring r) {
  if (Area(r) < 0) std::reverse(r.begin(), r.end());
  const Eigen::Vector2d c = Centroid(r);
  for (auto& p : r) p -= c;
  return r;
}

Ring FromMm(std::initializer_list<std::pair<double, double>> pts) {
  Ring r;
  for (const auto& [x, y] : pts) r.emplace_back(x / 1000, y / 1000);
  return Centred(r);
}

Ring Polar(int n, const std::function<double(double)>& radius_mm) {
  Ring r;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    const double rr = radius_mm(a) / 1000;
    r.emplace_back(rr * std::cos(a), rr * std::sin(a));
  }
  return Centred(r);
}

}  // namespace

std::vector<PartShape> PaperLikeParts() {
  std::vector<PartShape> p;
  // No.1: a six-pointed star with a notch on one point (detailed perimeter), ~76 mm.
  p.push_back({"no1_star", Polar(240, [](double a) {
                 const double k = std::fmod(a * 6 / (2 * M_PI), 1.0);
                 double r = 26 + 12 * (1 - std::abs(2 * k - 1));
                 if (a < 0.3) r -= 10;  // a cut-off point breaks the symmetry
                 return r;
               }),
               0.03, false, false});
  // No.2: a small gear, 10 teeth, 46 mm.
  p.push_back({"no2_gear", Polar(200, [](double a) {
                 const double k = std::fmod(a * 10 / (2 * M_PI), 1.0);
                 return (k < 0.5) ? 23.0 : 19.0;
               }),
               0.025, false, false});
  // No.3: the cylinder, 90 mm.
  p.push_back({"no3_cylinder", Polar(96, [](double) { return 45.0; }), 0.04, false, true});
  // No.4: an L, 90 x 60, arms 30 wide.
  p.push_back({"no4_L", FromMm({{0, 0}, {90, 0}, {90, 30}, {30, 30}, {30, 60}, {0, 60}}), 0.03,
               true, false});
  // No.5: a small cross with one short arm, 50 mm.
  p.push_back({"no5_cross", FromMm({{-9, -25}, {9, -25}, {9, -9}, {25, -9}, {25, 9}, {9, 9}, {9, 17},
                                    {-9, 17}, {-9, 9}, {-25, 9}, {-25, -9}, {-9, -9}}),
               0.025, false, false});
  // No.6: a rectangle, 100 x 50.
  p.push_back({"no6_rect", FromMm({{0, 0}, {100, 0}, {100, 50}, {0, 50}}), 0.02, true, false});
  // No.7: a T, 90 x 65, bar 28, stem 30 (similar to the L).
  p.push_back({"no7_T", FromMm({{0, 37}, {90, 37}, {90, 65}, {0, 65}, {0, 37}, {30, 37}, {30, 0},
                                {60, 0}, {60, 37}}),
               0.03, true, false});
  // Fix the T: a simple outline.
  p.back().outline = FromMm({{30, 0}, {60, 0}, {60, 37}, {90, 37}, {90, 65}, {0, 65}, {0, 37}, {30, 37}});
  return p;
}

Layout RandomLayout(const std::vector<PartShape>& parts, Rng& rng, double px, double py, double bx,
                    double by, double box_yaw_max) {
  Layout l;
  std::vector<int> cells(9);
  std::iota(cells.begin(), cells.end(), 0);
  std::shuffle(cells.begin(), cells.end(), rng.engine());
  const double pitch = 0.14;
  for (size_t i = 0; i < parts.size(); ++i) {
    const int c = cells[i];
    l.parts.push_back({static_cast<int>(i), px + ((c % 3) - 1) * pitch + rng.Uniform(-0.01, 0.01),
                       py + ((c / 3) - 1) * pitch + rng.Uniform(-0.01, 0.01),
                       rng.Uniform(-M_PI, M_PI)});
  }
  l.box_x = bx;
  l.box_y = by;
  l.box_yaw = rng.Uniform(-box_yaw_max, box_yaw_max);
  std::vector<int> slots(8);
  std::iota(slots.begin(), slots.end(), 0);
  std::shuffle(slots.begin(), slots.end(), rng.engine());
  const double c = std::cos(l.box_yaw), s = std::sin(l.box_yaw);
  for (size_t i = 0; i < parts.size(); ++i) {
    const int k = slots[i];
    const double lx = ((k % 4) - 1.5) * 0.13, ly = ((k / 4) - 0.5) * 0.13;
    const double yaw_in_box = rng.Uniform(-M_PI, M_PI);
    l.pockets.push_back({static_cast<int>(i), bx + c * lx - s * ly, by + s * lx + c * ly,
                         l.box_yaw + yaw_in_box});
  }
  return l;
}

Scene BuildScene(const std::vector<PartShape>& parts, const Layout& l, double gap_m,
                 bool with_gripper, const Pose* X_WC) {
  Scene s;
  // Table: top at z = 0.
  s.prisms.push_back({{{-0.8, -0.6}, {0.8, -0.6}, {0.8, 0.6}, {-0.8, 0.6}}, {}, -0.05, 0.0});
  for (const auto& p : l.parts) {
    s.prisms.push_back({Transform(parts[p.part].outline, p.x, p.y, p.yaw), {}, 0.0,
                        parts[p.part].height_m});
  }
  if (!l.pockets.empty()) {
    Prism plate;
    plate.outer = Transform({{-0.27, -0.14}, {0.27, -0.14}, {0.27, 0.14}, {-0.27, 0.14}}, l.box_x,
                            l.box_y, l.box_yaw);
    plate.z0 = 0;
    plate.z1 = l.box_top_z;
    for (const auto& h : l.pockets) {
      const Ring hole = Transform(Offset(parts[h.part].outline, gap_m), h.x, h.y, h.yaw);
      plate.holes.push_back(hole);
      s.prisms.push_back({hole, {}, 0.0,
                          l.box_top_z - l.pocket_depth_fraction * parts[h.part].height_m});
    }
    s.prisms.push_back(plate);
  }
  if (with_gripper && X_WC) {
    // Two fingers 0.15-0.3 m below the camera, towards the image top (+y of a LookDown camera).
    const Eigen::Vector3d c = X_WC->translation();
    const Eigen::Vector3d up_img = X_WC->linear() * Eigen::Vector3d(0, -1, 0);
    for (double side : {-0.04, 0.04}) {
      const Eigen::Vector2d centre = c.head<2>() + up_img.head<2>().normalized() * 0.1 +
                                     Eigen::Vector2d(side, 0);
      s.prisms.push_back({Transform({{-0.012, -0.02}, {0.012, -0.02}, {0.012, 0.02}, {-0.012, 0.02}},
                                    centre.x(), centre.y(), 0),
                          {}, c.z() - 0.3, c.z() - 0.15});
    }
  }
  return s;
}

}  // namespace kittwin::vision::testing
