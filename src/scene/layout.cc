#include "scene/layout.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "common/error.h"
#include "geometry/polygon_ops.h"

namespace kittwin::scene {
namespace {

using geometry::Polygon;


Polygon InWorld(const Polygon& p, const Pose& X) {
  return geometry::Transformed(p,
                               geometry::Pose2(X.translation().x(), X.translation().y(), Yaw(X)));
}

Polygon PlateOutline(const Scene& scene) {
  const double hx = scene.box.size_m.x() / 2, hy = scene.box.size_m.y() / 2;
  return Polygon{{{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}}, {}};
}

bool InsideArea(const Eigen::AlignedBox2d& b, const Area& a) {
  return (b.min().array() >= a.min_xy.array() - 1e-12).all() &&
         (b.max().array() <= a.max_xy.array() + 1e-12).all();
}

bool Overlap(const Polygon& a, const Polygon& b) {
  const Eigen::AlignedBox2d ba = geometry::Bounds(a), bb = geometry::Bounds(b);
  if (!ba.intersects(bb)) return false;
  for (const Polygon& p : geometry::Intersection({a}, {b}))
    if (geometry::Area(p) > 1e-12) return true;
  return false;
}

// A pose for `outline` (in its own frame) with random yaw in the area's range and a random
// position keeping its bounds inside the area; false if it cannot fit at the drawn yaw.
bool Draw(const Polygon& outline, const Area& area, double z, Rng& rng, Pose& X) {
  const double yaw = area.yaw_min_rad == area.yaw_max_rad
                         ? area.yaw_min_rad
                         : rng.Uniform(area.yaw_min_rad, area.yaw_max_rad);
  const Eigen::AlignedBox2d b =
      geometry::Bounds(geometry::Transformed(outline, geometry::Pose2(0, 0, yaw)));
  const Eigen::Vector2d lo = area.min_xy - b.min();
  const Eigen::Vector2d hi = area.max_xy - b.max();
  if ((lo.array() > hi.array()).any()) return false;
  const double x = rng.Uniform(lo.x(), hi.x());
  const double y = rng.Uniform(lo.y(), hi.y());
  X = PoseFromXyzRpy(x, y, z, 0, 0, yaw);
  return true;
}

}  // namespace

Layout SampleLayout(const Scene& scene, Rng& rng) {
  return SampleLayout(scene, rng, LayoutOptions{});
}

Layout SampleLayout(const Scene& scene, Rng& rng, const LayoutOptions& options) {
  const double z = scene.table_top_z();
  Layout layout;
  layout.X_WP.assign(scene.parts.size(), Pose::Identity());
  const Polygon plate = PlateOutline(scene);
  bool box_ok = false;
  for (int k = 0; k < options.attempts_per_part && !box_ok; ++k) {
    box_ok = Draw(plate, scene.box_area, z, rng, layout.X_WB);
  }
  if (!box_ok) throw InputError(scene.file.string() + ": box_area: the box plate does not fit");
  const Polygon plate_W = InWorld(plate, layout.X_WB);

  // Largest parts first; each footprint grown by half the margin so that grown footprints that
  // do not overlap are at least `margin` apart.
  std::vector<int> order(scene.parts.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return geometry::Area(scene.parts[a].footprint) > geometry::Area(scene.parts[b].footprint);
  });
  std::vector<Polygon> grown(scene.parts.size());
  for (size_t i = 0; i < scene.parts.size(); ++i) {
    grown[i] = geometry::Offset(Polygon{scene.parts[i].footprint.outer, {}},
                                options.part_margin_m / 2, 2e-4);
  }
  for (int restart = 0; restart < options.restarts; ++restart) {
    std::vector<Polygon> placed;
    bool all = true;
    for (int i : order) {
      bool ok = false;
      for (int k = 0; k < options.attempts_per_part && !ok; ++k) {
        Pose X;
        if (!Draw(scene.parts[i].footprint, scene.parts_area, z, rng, X)) continue;
        const Polygon g = InWorld(grown[i], X);
        ok = !Overlap(InWorld(Polygon{scene.parts[i].footprint.outer, {}}, X), plate_W);
        for (size_t j = 0; ok && j < placed.size(); ++j) ok = !Overlap(g, placed[j]);
        if (ok) {
          layout.X_WP[i] = X;
          placed.push_back(g);
        }
      }
      if (!ok) {
        all = false;
        break;
      }
    }
    if (all) return layout;
  }
  std::ostringstream ss;
  ss << scene.file.string() << ": parts_area: could not place the " << scene.parts.size()
     << " parts with " << options.part_margin_m * 1000 << " mm between them after "
     << options.restarts << " tries; make the area larger";
  throw InputError(ss.str());
}

int PocketOfPart(const Scene& scene, int part) {
  for (size_t i = 0; i < scene.box.pockets.size(); ++i)
    if (scene.box.pockets[i].part == part) return static_cast<int>(i);
  return -1;
}

Pose PocketPoseInWorld(const Scene& scene, const Layout& layout, int part) {
  const int k = PocketOfPart(scene, part);
  KITTWIN_DEMAND_MSG(k >= 0, "PocketPoseInWorld: the part has no pocket");
  return layout.X_WB * scene.box.pockets[k].X_BH;
}

std::string CheckLayout(const Scene& scene, const Layout& layout, double margin_m) {
  if (layout.X_WP.size() != scene.parts.size()) return "wrong number of part poses";
  const Polygon plate_W = InWorld(PlateOutline(scene), layout.X_WB);
  if (!InsideArea(geometry::Bounds(plate_W), scene.box_area)) return "the box is outside box_area";
  const double box_yaw = Yaw(layout.X_WB);
  if (box_yaw < scene.box_area.yaw_min_rad - 1e-9 || box_yaw > scene.box_area.yaw_max_rad + 1e-9) {
    // Yaw ranges may exceed (-pi, pi]; compare modulo 2 pi.
    bool ok = false;
    for (int k = -2; k <= 2 && !ok; ++k) {
      const double y = box_yaw + 2 * M_PI * k;
      ok = y >= scene.box_area.yaw_min_rad - 1e-9 && y <= scene.box_area.yaw_max_rad + 1e-9;
    }
    if (!ok) return "the box yaw is outside box_area's yaw range";
  }
  std::vector<Polygon> fp;
  for (size_t i = 0; i < scene.parts.size(); ++i) {
    fp.push_back(InWorld(Polygon{scene.parts[i].footprint.outer, {}}, layout.X_WP[i]));
    if (!InsideArea(geometry::Bounds(fp.back()), scene.parts_area))
      return "part " + scene.parts[i].name + " is outside parts_area";
    if (std::abs(layout.X_WP[i].translation().z() - scene.table_top_z()) > 1e-9)
      return "part " + scene.parts[i].name + " is not on the table";
    if (Overlap(fp.back(), plate_W)) return "part " + scene.parts[i].name + " lies on the box";
  }
  for (size_t i = 0; i < fp.size(); ++i) {
    for (size_t j = i + 1; j < fp.size(); ++j) {
      // Gap between footprints: the smallest vertex-to-boundary distance both ways.
      if (Overlap(fp[i], fp[j]))
        return "parts " + scene.parts[i].name + " and " + scene.parts[j].name + " overlap";
      double gap = 1e300;
      for (const auto& p : fp[i].outer) gap = std::min(gap, geometry::DistanceToBoundary(fp[j], p));
      for (const auto& p : fp[j].outer) gap = std::min(gap, geometry::DistanceToBoundary(fp[i], p));
      if (gap < margin_m - 1e-6) {
        std::ostringstream ss;
        ss << "parts " << scene.parts[i].name << " and " << scene.parts[j].name << " are "
           << gap * 1000 << " mm apart, less than " << margin_m * 1000 << " mm";
        return ss.str();
      }
    }
  }
  return "";
}

}  // namespace kittwin::scene
