#include "scene/kitting_box.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "common/error.h"
#include "geometry/mesh_builders.h"
#include "geometry/polygon_ops.h"

namespace kittwin::scene {
namespace {

using geometry::Polygon;
using geometry::Ring;

Ring Rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// One pocket being placed: its outline turned by `yaw` about the part frame's origin.
struct Item {
  int part = -1;
  double yaw = 0.0;
  Polygon outline;  // turned, in a frame at the part's origin
  Eigen::AlignedBox2d box;
  double w() const { return box.sizes().x(); }
  double h() const { return box.sizes().y(); }
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  // where the part origin goes in the plate
  Eigen::AlignedBox2d cell;                          // the item's share of the plate
};

struct Packing {
  std::vector<Item> items;
  double width = 0, height = 0;
};

// Shelf packing: items by decreasing height into rows no wider than max_width; rows centred.
Packing Shelf(std::vector<Item> items, double max_width, double wall) {
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.h() > b.h(); });
  struct Row {
    std::vector<size_t> members;
    double used = 0, height = 0;
  };
  std::vector<Row> rows;
  for (size_t i = 0; i < items.size(); ++i) {
    if (rows.empty() || rows.back().used + items[i].w() + wall > max_width + 1e-12) {
      rows.push_back(Row{{}, wall, 0.0});
    }
    Row& r = rows.back();
    r.members.push_back(i);
    r.used += items[i].w() + wall;
    r.height = std::max(r.height, items[i].h());
  }
  Packing p;
  for (const Row& r : rows) p.width = std::max(p.width, r.used);
  double y = wall;
  for (const Row& r : rows) {
    double x = wall + 0.5 * (p.width - r.used);  // centre the row
    for (size_t k = 0; k < r.members.size(); ++k) {
      Item& it = items[r.members[k]];
      const double y0 = y + 0.5 * (r.height - it.h());
      it.offset = Eigen::Vector2d(x, y0) - it.box.min();
      // Cell: from the middle of the wall on each side, the full row band.
      const double left = x - wall / 2;
      const double right = x + it.w() + wall / 2;
      it.cell = Eigen::AlignedBox2d(Eigen::Vector2d(left, y - wall / 2),
                                    Eigen::Vector2d(right, y + r.height + wall / 2));
      x += it.w() + wall;
    }
    y += r.height + wall;
  }
  p.height = y;
  p.items = std::move(items);
  return p;
}

void AddPrisms(const Polygon& region, double z0, double z1,
               std::vector<geometry::ConvexPrism>& out) {
  if (!(z1 > z0)) return;
  for (Ring& r : geometry::ConvexPieces(region)) out.push_back({std::move(r), z0, z1});
}

// Adds `regions` extruded over [z0, z1] to the mesh, and to the collision pieces cut into
// square tiles of `tile` (0: no tiles) so that every prism is small and local: Bullet's compound
// then pairs a part's hulls only with the prisms next to them. Full tiles in a row are merged.
void AddRegion(const std::vector<Polygon>& regions, double z0, double z1, double tile,
               std::vector<geometry::ConvexPrism>& pieces, geometry::TriangleMesh& mesh) {
  if (!(z1 > z0)) return;
  for (const Polygon& p : regions) {
    if (geometry::Area(p) < 1e-10) continue;  // slivers from rounding
    geometry::Append(mesh, geometry::Extrude(p, z0, z1));
    const Eigen::AlignedBox2d b = geometry::Bounds(p);
    if (tile <= 0 || b.sizes().maxCoeff() <= tile) {
      AddPrisms(p, z0, z1, pieces);
      continue;
    }
    const int nx = static_cast<int>(std::ceil(b.sizes().x() / tile - 1e-9));
    const int ny = static_cast<int>(std::ceil(b.sizes().y() / tile - 1e-9));
    const double tx = b.sizes().x() / nx, ty = b.sizes().y() / ny;
    for (int j = 0; j < ny; ++j) {
      const double y0 = b.min().y() + j * ty, y1 = (j + 1 == ny) ? b.max().y() : y0 + ty;
      int run_start = -1;  // a run of full tiles in this row
      auto flush = [&](int end) {
        if (run_start < 0) return;
        const double x0 = b.min().x() + run_start * tx;
        const double x1 = (end == nx) ? b.max().x() : b.min().x() + end * tx;
        pieces.push_back({Rect(x0, y0, x1, y1), z0, z1});
        run_start = -1;
      };
      for (int i = 0; i < nx; ++i) {
        const double x0 = b.min().x() + i * tx, x1 = (i + 1 == nx) ? b.max().x() : x0 + tx;
        const Polygon cell{Rect(x0, y0, x1, y1), {}};
        const std::vector<Polygon> parts = geometry::Intersection({p}, {cell});
        double area = 0;
        for (const Polygon& q : parts) area += geometry::Area(q);
        const bool full = parts.size() == 1 && parts[0].holes.empty() &&
                          area >= (x1 - x0) * (y1 - y0) * (1 - 1e-9);
        if (full) {
          if (run_start < 0) run_start = i;
          continue;
        }
        flush(i);
        for (const Polygon& q : parts) {
          if (geometry::Area(q) > 1e-12) AddPrisms(q, z0, z1, pieces);
        }
      }
      flush(nx);
    }
  }
}

}  // namespace

BoxSpec MakeKittingBox(const std::vector<PartSpec>& parts, const BoxOptions& o) {
  auto bad = [](const std::string& what) { throw InputError("kitting box: " + what); };
  if (parts.empty()) bad("no parts to make pockets for");
  if (!(o.clearance_m >= 0 && o.clearance_m <= 0.05)) bad("clearance must be in [0, 50] mm");
  if (!(o.depth_fraction > 0 && o.depth_fraction < 1)) bad("depth_fraction must be in (0, 1)");
  if (!(o.wall_m >= 0.002)) bad("walls must be at least 2 mm");
  if (!(o.floor_m >= 0.002)) bad("the floor must be at least 2 mm thick");

  const double half_gap = 0.5 * o.clearance_m;
  std::vector<Item> items;
  double max_depth = 0;
  for (size_t i = 0; i < parts.size(); ++i) {
    const PartSpec& part = parts[i];
    // Fewer pocket edges = fewer collision prisms (each prism can hold one pocket edge only).
    const Polygon pocket = geometry::Simplified(
        half_gap > 0 ? geometry::Offset(part.footprint, half_gap, o.arc_tolerance_m)
                     : geometry::Normalized(part.footprint),
        o.simplify_tolerance_m);
    if (pocket.outer.empty()) bad("part " + part.name + " has an empty pocket");
    max_depth = std::max(max_depth, o.depth_fraction * part.height_m);
    Item it;
    it.part = static_cast<int>(i);
    it.outline = pocket;
    if (o.align_pockets && !part.rotationally_symmetric)
      it.yaw = geometry::MinAreaRectangleYaw(pocket);
    items.push_back(it);
  }

  // Try landscape and portrait pockets and a range of row widths; keep the smallest plate
  // (ties: the squarer one).
  Packing best;
  double best_score = std::numeric_limits<double>::infinity();
  for (int portrait = 0; portrait < 2; ++portrait) {
    std::vector<Item> turned = items;
    double widest = 0, total = 0;
    for (Item& it : turned) {
      Polygon q = geometry::Transformed(it.outline, geometry::Pose2(0, 0, it.yaw));
      Eigen::AlignedBox2d b = geometry::Bounds(q);
      const bool is_portrait = b.sizes().y() > b.sizes().x();
      if (is_portrait != static_cast<bool>(portrait) && !parts[it.part].rotationally_symmetric) {
        it.yaw += M_PI / 2;
        q = geometry::Transformed(it.outline, geometry::Pose2(0, 0, it.yaw));
        b = geometry::Bounds(q);
      }
      it.outline = q;
      it.box = b;
      widest = std::max(widest, it.w());
      total += it.w();
    }
    for (int step = 0; step <= 40; ++step) {
      const double max_width =
          o.wall_m + widest + o.wall_m + (total - widest + o.wall_m * turned.size()) * step / 40.0;
      Packing p = Shelf(turned, max_width, o.wall_m);
      const double area = p.width * p.height;
      const double aspect = std::max(p.width, p.height) / std::min(p.width, p.height);
      const double score = area * (1.0 + 0.05 * (aspect - 1.0));
      if (score < best_score - 1e-15) {
        best_score = score;
        best = std::move(p);
      }
    }
  }

  // Plate sizes in whole 0.01 mm, so the rim lies on Clipper's grid (pieces stay inside it).
  best.width = std::ceil(best.width * 1e5 - 1e-6) / 1e5;
  best.height = std::ceil(best.height * 1e5 - 1e-6) / 1e5;

  BoxSpec box;
  box.clearance_m = o.clearance_m;
  box.depth_fraction = o.depth_fraction;
  box.wall_m = o.wall_m;
  box.floor_m = o.floor_m;
  const double top = o.floor_m + max_depth;
  box.size_m = Eigen::Vector3d(best.width, best.height, top);
  const Eigen::Vector2d centre(best.width / 2, best.height / 2);

  // Pockets in B (plate centre at the origin).
  std::vector<Polygon> pocket_in_B(parts.size());
  std::vector<Eigen::AlignedBox2d> cells;
  std::vector<int> cell_part;
  box.pockets.resize(parts.size());
  for (const Item& it : best.items) {
    const Eigen::Vector2d t = it.offset - centre;
    const Polygon placed = geometry::Transformed(it.outline, geometry::Pose2(t.x(), t.y(), 0.0));
    const Eigen::Vector2d c = geometry::Centroid(placed);
    const double depth = o.depth_fraction * parts[it.part].height_m;
    Pocket& pocket = box.pockets[it.part];
    pocket.part = it.part;
    pocket.depth_m = depth;
    pocket.X_BH = PoseFromXyzRpy(c.x(), c.y(), top, 0, 0, it.yaw);
    // Outline in H: undo the translation to the centroid and the yaw.
    pocket.outline = geometry::Transformed(placed, geometry::Pose2(c.x(), c.y(), it.yaw).inverse());
    // The part frame sits at t with the same yaw: X_HP = X_BH^-1 X_BP.
    const Pose X_BP = PoseFromXyzRpy(t.x(), t.y(), top - depth, 0, 0, it.yaw);
    pocket.X_HP = pocket.X_BH.inverse() * X_BP;
    pocket_in_B[it.part] = placed;
    Eigen::AlignedBox2d cell(it.cell.min() - centre, it.cell.max() - centre);
    cells.push_back(cell);
    cell_part.push_back(it.part);
  }

  // Collision pieces and the visual mesh.
  const double hx = best.width / 2, hy = best.height / 2;
  const Polygon plate{Rect(-hx, -hy, hx, hy), {}};
  box.pieces.push_back({plate.outer, 0.0, o.floor_m});  // floor slab
  geometry::Append(box.mesh, geometry::Extrude(plate, 0.0, o.floor_m));
  std::vector<Polygon> cell_polygons;
  for (size_t k = 0; k < cells.size(); ++k) {
    const Eigen::AlignedBox2d& b = cells[k];
    const Polygon cell{Rect(b.min().x(), b.min().y(), b.max().x(), b.max().y()), {}};
    cell_polygons.push_back(cell);
    const Polygon& pocket = pocket_in_B[cell_part[k]];
    // Rim around this pocket: the cell minus the pocket's outer ring (islands added below).
    AddRegion(geometry::Difference({cell}, {Polygon{pocket.outer, {}}}), o.floor_m, top, o.tile_m,
              box.pieces, box.mesh);
    // Islands (the holes of a part leave pins standing in the pocket), full height.
    for (const Ring& h : pocket.holes) {
      Ring island(h.rbegin(), h.rend());
      AddRegion({Polygon{island, {}}}, o.floor_m, top, o.tile_m, box.pieces, box.mesh);
    }
    // Filler under a pocket shallower than the deepest one.
    const double floor_z = top - box.pockets[cell_part[k]].depth_m;
    if (floor_z > o.floor_m + 1e-9)
      AddRegion({pocket}, o.floor_m, floor_z, 0.0, box.pieces, box.mesh);
  }
  // What the cells leave of the plate (row ends, between rows): full height.
  AddRegion(geometry::Difference({plate}, cell_polygons), o.floor_m, top, 0.0, box.pieces,
            box.mesh);
  return box;
}

}  // namespace kittwin::scene
