#include "geometry/mesh_builders.h"

#include <cmath>
#include <map>
#include <sstream>
#include <utility>

#include "common/error.h"
#include "geometry/polygon_ops.h"

namespace kittwin::geometry {

TriangleMesh Extrude(const Polygon& polygon, double z0, double z1) {
  if (!(z1 > z0)) {
    std::ostringstream ss;
    ss << "Extrude: z1 (" << z1 << ") must be above z0 (" << z0 << ")";
    throw InputError(ss.str());
  }
  const Polygon p = Normalized(polygon);
  const std::vector<Eigen::Vector2d> v2 = PolygonVertices(p);
  const std::vector<Eigen::Vector3i> caps = Triangulate(p);
  const int n = static_cast<int>(v2.size());
  TriangleMesh mesh;
  mesh.vertices.reserve(2 * n);
  for (const auto& v : v2) mesh.vertices.emplace_back(v.x(), v.y(), z0);
  for (const auto& v : v2) mesh.vertices.emplace_back(v.x(), v.y(), z1);
  for (const auto& t : caps) {
    mesh.triangles.emplace_back(t[0] + n, t[1] + n, t[2] + n);  // top, CCW seen from +z
    mesh.triangles.emplace_back(t[0], t[2], t[1]);              // bottom, reversed
  }
  // Sides: outer ring CCW and holes CW, so for edge (i -> j) the outward side is on the right.
  int first = 0;
  auto sides = [&](int count) {
    for (int k = 0; k < count; ++k) {
      const int i = first + k;
      const int j = first + (k + 1) % count;
      mesh.triangles.emplace_back(i, j, j + n);
      mesh.triangles.emplace_back(i, j + n, i + n);
    }
    first += count;
  };
  sides(static_cast<int>(p.outer.size()));
  for (const Ring& h : p.holes) sides(static_cast<int>(h.size()));
  return mesh;
}

TriangleMesh PrismMesh(const ConvexPrism& prism) {
  return Extrude(Polygon{prism.outline, {}}, prism.z_min, prism.z_max);
}

TriangleMesh MakeBox(const Eigen::Vector3d& size) {
  const Eigen::Vector3d h = 0.5 * size;
  Polygon rect;
  rect.outer = {{-h.x(), -h.y()}, {h.x(), -h.y()}, {h.x(), h.y()}, {-h.x(), h.y()}};
  return Extrude(rect, -h.z(), h.z());
}

TriangleMesh MakeCylinder(double radius, double length, int segments) {
  KITTWIN_DEMAND(segments >= 3 && radius > 0 && length > 0);
  TriangleMesh mesh;
  const double h = 0.5 * length;
  for (int k = 0; k < segments; ++k) {
    const double a = 2 * M_PI * k / segments;
    mesh.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -h);
  }
  for (int k = 0; k < segments; ++k) {
    const double a = 2 * M_PI * k / segments;
    mesh.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), h);
  }
  const int bottom = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0, 0, -h);
  const int top = bottom + 1;
  mesh.vertices.emplace_back(0, 0, h);
  for (int k = 0; k < segments; ++k) {
    const int i = k, j = (k + 1) % segments;
    mesh.triangles.emplace_back(i, j, j + segments);
    mesh.triangles.emplace_back(i, j + segments, i + segments);
    mesh.triangles.emplace_back(top, i + segments, j + segments);
    mesh.triangles.emplace_back(bottom, j, i);
  }
  return mesh;
}

TriangleMesh MakeSphere(double r, int n) {
  KITTWIN_DEMAND(n >= 3 && r > 0);
  const int rings = std::max(2, n / 2);
  TriangleMesh mesh;
  mesh.vertices.emplace_back(0, 0, -r);  // south pole: 0
  for (int i = 1; i < rings; ++i) {
    const double phi = -M_PI / 2 + M_PI * i / rings;
    for (int k = 0; k < n; ++k) {
      const double a = 2 * M_PI * k / n;
      mesh.vertices.emplace_back(r * std::cos(phi) * std::cos(a), r * std::cos(phi) * std::sin(a),
                                 r * std::sin(phi));
    }
  }
  const int north = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0, 0, r);
  auto at = [n](int ring, int k) { return 1 + (ring - 1) * n + (k % n); };
  for (int k = 0; k < n; ++k) mesh.triangles.emplace_back(0, at(1, k + 1), at(1, k));
  for (int i = 1; i < rings - 1; ++i) {
    for (int k = 0; k < n; ++k) {
      mesh.triangles.emplace_back(at(i, k), at(i, k + 1), at(i + 1, k + 1));
      mesh.triangles.emplace_back(at(i, k), at(i + 1, k + 1), at(i + 1, k));
    }
  }
  for (int k = 0; k < n; ++k)
    mesh.triangles.emplace_back(north, at(rings - 1, k), at(rings - 1, k + 1));
  return mesh;
}

void Transform(TriangleMesh& mesh, const Pose& X) {
  for (auto& v : mesh.vertices) v = X * v;
}

void Append(TriangleMesh& dst, const TriangleMesh& src) {
  const int offset = static_cast<int>(dst.vertices.size());
  dst.vertices.insert(dst.vertices.end(), src.vertices.begin(), src.vertices.end());
  for (const auto& t : src.triangles)
    dst.triangles.push_back(t + Eigen::Vector3i::Constant(offset));
}

double SignedVolume(const TriangleMesh& mesh) {
  double v = 0.0;
  for (const auto& t : mesh.triangles) {
    v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  return v / 6.0;
}

bool IsClosedManifold(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> count;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++count[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [e, c] : count) {
    if (c != 1) return false;
    auto it = count.find({e.second, e.first});
    if (it == count.end() || it->second != 1) return false;
  }
  return !mesh.triangles.empty();
}

Eigen::AlignedBox3d Bounds(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) box.extend(v);
  return box;
}

}  // namespace kittwin::geometry
