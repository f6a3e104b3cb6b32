#include "geometry/polygon_ops.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <polyclipping/clipper.hpp>
#include <sstream>
#include <utility>

#include "common/error.h"

namespace kittwin::geometry {
namespace {

namespace cl = ClipperLib;

// Clipper works on integers: 1e8 per metre (10 nm). Coordinates below ~10 m stay in Clipper's
// fast 32-bit-product range.
constexpr double kScale = 1e8;

using V2 = Eigen::Vector2d;

double Cross(const V2& a, const V2& b, const V2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

cl::Path ToPath(const Ring& ring) {
  cl::Path path;
  path.reserve(ring.size());
  for (const V2& p : ring) {
    path.emplace_back(static_cast<cl::cInt>(std::llround(p.x() * kScale)),
                      static_cast<cl::cInt>(std::llround(p.y() * kScale)));
  }
  return path;
}

Ring ToRing(const cl::Path& path) {
  Ring ring;
  ring.reserve(path.size());
  for (const cl::IntPoint& p : path) {
    ring.emplace_back(static_cast<double>(p.X) / kScale, static_cast<double>(p.Y) / kScale);
  }
  return ring;
}

cl::Paths ToPaths(const Polygon& polygon) {
  cl::Paths paths;
  paths.push_back(ToPath(polygon.outer));
  for (const Ring& h : polygon.holes) paths.push_back(ToPath(h));
  return paths;
}

// Collects the polygons of a PolyTree: each outer node with its hole children; islands inside
// holes become polygons of their own.
void CollectPolygons(const cl::PolyNode& node, std::vector<Polygon>& out) {
  for (const cl::PolyNode* child : node.Childs) {
    if (child->IsHole()) continue;
    Polygon polygon;
    cl::Path outer = child->Contour;
    cl::CleanPolygon(outer, 1.415);
    if (outer.size() < 3) continue;
    polygon.outer = ToRing(outer);
    for (const cl::PolyNode* hole : child->Childs) {
      cl::Path h = hole->Contour;
      cl::CleanPolygon(h, 1.415);
      if (h.size() >= 3) polygon.holes.push_back(ToRing(h));
      CollectPolygons(*hole, out);
    }
    out.push_back(Normalized(polygon));
  }
}

std::vector<Polygon> SortedByArea(std::vector<Polygon> polygons) {
  std::stable_sort(polygons.begin(), polygons.end(),
                   [](const Polygon& a, const Polygon& b) { return Area(a) > Area(b); });
  return polygons;
}

std::vector<Polygon> RunClipper(cl::ClipType type, const std::vector<Polygon>& subject,
                                const std::vector<Polygon>& clip) {
  cl::Clipper clipper;
  for (const Polygon& p : subject) {
    Polygon n = Normalized(p);
    clipper.AddPaths(ToPaths(n), cl::ptSubject, true);
  }
  for (const Polygon& p : clip) {
    Polygon n = Normalized(p);
    clipper.AddPaths(ToPaths(n), cl::ptClip, true);
  }
  cl::PolyTree tree;
  clipper.Execute(type, tree, cl::pftNonZero, cl::pftNonZero);
  std::vector<Polygon> out;
  CollectPolygons(tree, out);
  return SortedByArea(std::move(out));
}

double PointSegmentDistance(const V2& p, const V2& a, const V2& b) {
  const V2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// Winding-number point-in-ring test; boundary handled by the caller.
bool InsideRing(const Ring& ring, const V2& p) {
  int winding = 0;
  const size_t n = ring.size();
  for (size_t i = 0; i < n; ++i) {
    const V2& a = ring[i];
    const V2& b = ring[(i + 1) % n];
    if (a.y() <= p.y()) {
      if (b.y() > p.y() && Cross(a, b, p) > 0) ++winding;
    } else {
      if (b.y() <= p.y() && Cross(a, b, p) < 0) --winding;
    }
  }
  return winding != 0;
}

double RingBoundaryDistance(const Ring& ring, const V2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < ring.size(); ++i) {
    d = std::min(d, PointSegmentDistance(p, ring[i], ring[(i + 1) % ring.size()]));
  }
  return d;
}

// Proper crossing of segments ab and cd (touching at end points or collinear overlap excluded).
bool SegmentsCross(const V2& a, const V2& b, const V2& c, const V2& d) {
  const double d1 = Cross(a, b, c), d2 = Cross(a, b, d);
  const double d3 = Cross(c, d, a), d4 = Cross(c, d, b);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// Segments intersect in any way (including touching), for self-intersection checks.
bool SegmentsIntersect(const V2& a, const V2& b, const V2& c, const V2& d) {
  const double d1 = Cross(a, b, c), d2 = Cross(a, b, d);
  const double d3 = Cross(c, d, a), d4 = Cross(c, d, b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  auto on = [](const V2& p, const V2& q, const V2& r, double cr) {
    return cr == 0 && std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
  };
  return on(a, b, c, d1) || on(a, b, d, d2) || on(c, d, a, d3) || on(c, d, b, d4);
}

Ring Cleaned(const Ring& ring) {
  Ring out;
  for (const V2& p : ring) {
    if (!out.empty() && out.back() == p) continue;
    out.push_back(p);
  }
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

// ---------------------------------------------------------------------------------------------
// Ear clipping with hole bridging. Nodes of a circular doubly linked list over vertex indices.

struct Node {
  int index;  // into the vertex array
  V2 p;
  int prev = -1, next = -1;
};

class EarClipper {
 public:
  explicit EarClipper(const std::vector<V2>& vertices) : vertices_(vertices) {}

  // Adds a ring (vertex indices in the desired orientation) as a circular list; returns a node.
  int AddRing(const std::vector<int>& indices) {
    const int first = static_cast<int>(nodes_.size());
    const int n = static_cast<int>(indices.size());
    for (int k = 0; k < n; ++k) {
      nodes_.push_back({indices[k], vertices_[indices[k]]});
    }
    for (int k = 0; k < n; ++k) {
      nodes_[first + k].next = first + (k + 1) % n;
      nodes_[first + k].prev = first + (k + n - 1) % n;
    }
    return first;
  }

  // Bridges the hole list starting anywhere at `hole` into the outer list containing `outer`.
  void BridgeHole(int hole, int outer) {
    // M: the hole's vertex with the largest x (ties: smallest y).
    int m = hole;
    for (int k = nodes_[hole].next; k != hole; k = nodes_[k].next) {
      const V2& a = nodes_[k].p;
      const V2& b = nodes_[m].p;
      if (a.x() > b.x() || (a.x() == b.x() && a.y() < b.y())) m = k;
    }
    const int p = FindBridge(m, outer);
    if (p < 0) throw InputError("polygon: a hole could not be bridged to the outer ring");
    // Splice: ... p -> m -> (hole ...) -> m' -> p' -> (after p) ...
    const int m2 = Clone(m);
    const int p2 = Clone(p);
    const int p_next = nodes_[p].next;
    const int m_prev = nodes_[m].prev;
    nodes_[p].next = m;
    nodes_[m].prev = p;
    nodes_[m_prev].next = m2;
    nodes_[m2].prev = m_prev;
    nodes_[m2].next = p2;
    nodes_[p2].prev = m2;
    nodes_[p2].next = p_next;
    nodes_[p_next].prev = p2;
  }

  // Clips ears from the list containing `start`, appending CCW triangles of vertex indices.
  void Run(int start, std::vector<Eigen::Vector3i>& triangles) {
    int count = 1;
    for (int k = nodes_[start].next; k != start; k = nodes_[k].next) ++count;
    int ear = start;
    int stalls = 0;
    while (count > 3) {
      const int a = nodes_[ear].prev, c = nodes_[ear].next;
      if (IsEar(a, ear, c)) {
        triangles.emplace_back(nodes_[a].index, nodes_[ear].index, nodes_[c].index);
        Remove(ear);
        --count;
        ear = c;
        stalls = 0;
        continue;
      }
      ear = c;
      if (++stalls >= count) {
        // No ear in a full turn: drop one degenerate (zero-area) vertex, else give up.
        int k = ear;
        bool dropped = false;
        for (int s = 0; s < count; ++s, k = nodes_[k].next) {
          if (Cross(nodes_[nodes_[k].prev].p, nodes_[k].p, nodes_[nodes_[k].next].p) == 0.0) {
            const int nx = nodes_[k].next;
            Remove(k);
            --count;
            ear = nx;
            dropped = true;
            break;
          }
        }
        if (!dropped) {
          throw InputError("polygon: cannot be triangulated (self-intersecting or degenerate)");
        }
        stalls = 0;
      }
    }
    if (count == 3) {
      const int a = nodes_[ear].prev, c = nodes_[ear].next;
      if (Cross(nodes_[a].p, nodes_[ear].p, nodes_[c].p) > 0) {
        triangles.emplace_back(nodes_[a].index, nodes_[ear].index, nodes_[c].index);
      }
    }
  }

 private:
  int Clone(int k) {
    Node n = nodes_[k];
    nodes_.push_back(n);
    return static_cast<int>(nodes_.size()) - 1;
  }

  void Remove(int k) {
    nodes_[nodes_[k].prev].next = nodes_[k].next;
    nodes_[nodes_[k].next].prev = nodes_[k].prev;
  }

  static bool InTriangle(const V2& a, const V2& b, const V2& c, const V2& p) {
    // Closed triangle (a, b, c counter-clockwise).
    return Cross(a, b, p) >= 0 && Cross(b, c, p) >= 0 && Cross(c, a, p) >= 0;
  }

  bool IsEar(int ia, int ib, int ic) const {
    const V2& a = nodes_[ia].p;
    const V2& b = nodes_[ib].p;
    const V2& c = nodes_[ic].p;
    if (Cross(a, b, c) <= 0) return false;
    for (int k = nodes_[ic].next; k != ia; k = nodes_[k].next) {
      const V2& p = nodes_[k].p;
      if (p == a || p == b || p == c) continue;
      if (InTriangle(a, b, c, p)) return false;
    }
    return true;
  }

  // True if the segment from node k towards point q starts inside the polygon's angle at k.
  bool LocallyInside(int k, const V2& q) const {
    const V2& a = nodes_[nodes_[k].prev].p;
    const V2& b = nodes_[k].p;
    const V2& c = nodes_[nodes_[k].next].p;
    if (Cross(a, b, c) >= 0) {  // convex corner
      return Cross(b, c, q) >= 0 && Cross(a, b, q) >= 0;
    }
    return Cross(b, c, q) >= 0 || Cross(a, b, q) >= 0;  // reflex corner
  }

  // David Eberly's visible-vertex search: cast a ray from M to +x, take the nearest hit edge's
  // end point with the larger x, and replace it by the reflex vertex inside the triangle
  // (M, hit, P) closest in angle to the ray.
  int FindBridge(int m, int outer) const {
    const V2 M = nodes_[m].p;
    double best_x = std::numeric_limits<double>::infinity();
    int candidate = -1;
    int k = outer;
    do {
      const int nk = nodes_[k].next;
      const V2& a = nodes_[k].p;
      const V2& b = nodes_[nk].p;
      if (a.y() != b.y() && std::min(a.y(), b.y()) <= M.y() && M.y() <= std::max(a.y(), b.y())) {
        const double x = a.x() + (M.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
        if (x >= M.x() && x < best_x) {
          best_x = x;
          if (a.y() == M.y() && a.x() == x) {
            candidate = k;
          } else if (b.y() == M.y() && b.x() == x) {
            candidate = nk;
          } else {
            candidate = a.x() > b.x() ? k : nk;
          }
        }
      }
      k = nk;
    } while (k != outer);
    if (candidate < 0) return -1;
    const V2 I(best_x, M.y());
    const V2 P = nodes_[candidate].p;
    // Vertices in the triangle (M, I, P) may hide P; take the one closest in angle to the ray.
    int best = candidate;
    double best_tan = std::numeric_limits<double>::infinity();
    const bool exact_hit = (P == I);
    k = outer;
    do {
      const V2& q = nodes_[k].p;
      bool inside = false;
      if (exact_hit) {
        inside = (q == P);
      } else if (q.x() >= M.x() && q.x() <= std::max(I.x(), P.x())) {
        const double s = Cross(M, I, P);
        if (s > 0)
          inside = InTriangle(M, I, P, q);
        else if (s < 0)
          inside = InTriangle(M, P, I, q);
      }
      if (inside && LocallyInside(k, M)) {
        const double dy = std::abs(q.y() - M.y());
        const double dx = q.x() - M.x();
        const double t =
            dx > 0 ? dy / dx : (dy == 0 ? 0.0 : std::numeric_limits<double>::infinity());
        if (t < best_tan ||
            (t == best_tan && (q - M).squaredNorm() < (nodes_[best].p - M).squaredNorm())) {
          best = k;
          best_tan = t;
        }
      }
      k = nodes_[k].next;
    } while (k != outer);
    return best;
  }

  const std::vector<V2>& vertices_;
  std::vector<Node> nodes_;
};

}  // namespace

double SignedArea(const Ring& ring) {
  double a = 0.0;
  const size_t n = ring.size();
  for (size_t i = 0; i < n; ++i) {
    const V2& p = ring[i];
    const V2& q = ring[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

double Area(const Polygon& polygon) {
  double a = std::abs(SignedArea(polygon.outer));
  for (const Ring& h : polygon.holes) a -= std::abs(SignedArea(h));
  return a;
}

Eigen::Vector2d Centroid(const Polygon& polygon) {
  const Polygon p = Normalized(polygon);
  double area = 0.0;
  V2 sum = V2::Zero();
  auto add = [&](const Ring& ring) {
    const size_t n = ring.size();
    for (size_t i = 0; i < n; ++i) {
      const V2& a = ring[i];
      const V2& b = ring[(i + 1) % n];
      const double c = a.x() * b.y() - b.x() * a.y();
      area += c;
      sum += (a + b) * c;
    }
  };
  add(p.outer);
  for (const Ring& h : p.holes) add(h);
  KITTWIN_DEMAND_MSG(area != 0.0, "Centroid of a polygon without area");
  return sum / (3.0 * area);
}

Polygon Normalized(const Polygon& polygon) {
  Polygon out;
  out.outer = Cleaned(polygon.outer);
  if (SignedArea(out.outer) < 0) std::reverse(out.outer.begin(), out.outer.end());
  for (const Ring& h : polygon.holes) {
    Ring r = Cleaned(h);
    if (SignedArea(r) > 0) std::reverse(r.begin(), r.end());
    out.holes.push_back(std::move(r));
  }
  return out;
}

std::string ValidatePolygon(const Polygon& polygon) {
  const Polygon p = Normalized(polygon);
  std::vector<const Ring*> rings{&p.outer};
  for (const Ring& h : p.holes) rings.push_back(&h);
  for (size_t r = 0; r < rings.size(); ++r) {
    const std::string name = r == 0 ? "outer ring" : "hole " + std::to_string(r - 1);
    if (rings[r]->size() < 3) return name + " has fewer than 3 points";
    if (std::abs(SignedArea(*rings[r])) < 1e-14) return name + " has no area";
    for (const V2& v : *rings[r]) {
      if (!std::isfinite(v.x()) || !std::isfinite(v.y())) return name + " has a non-finite point";
    }
  }
  // Edges of all rings must not intersect except adjacent edges of one ring at their vertex.
  struct Edge {
    size_t ring, i;
    V2 a, b;
  };
  std::vector<Edge> edges;
  for (size_t r = 0; r < rings.size(); ++r) {
    const Ring& ring = *rings[r];
    for (size_t i = 0; i < ring.size(); ++i)
      edges.push_back({r, i, ring[i], ring[(i + 1) % ring.size()]});
  }
  for (size_t e = 0; e < edges.size(); ++e) {
    for (size_t f = e + 1; f < edges.size(); ++f) {
      const Edge& E = edges[e];
      const Edge& F = edges[f];
      const double min_x = std::max(std::min(E.a.x(), E.b.x()), std::min(F.a.x(), F.b.x()));
      const double max_x = std::min(std::max(E.a.x(), E.b.x()), std::max(F.a.x(), F.b.x()));
      if (min_x > max_x) continue;
      if (E.ring == F.ring) {
        const size_t n = rings[E.ring]->size();
        const bool adjacent = (E.i + 1) % n == F.i || (F.i + 1) % n == E.i;
        if (adjacent) {
          // Adjacent edges may only share their common vertex: reject folding back.
          const V2& shared = (E.i + 1) % n == F.i ? E.b : E.a;
          const V2& e_other = (E.i + 1) % n == F.i ? E.a : E.b;
          const V2& f_other = (E.i + 1) % n == F.i ? F.b : F.a;
          if (Cross(e_other, shared, f_other) == 0.0 &&
              (e_other - shared).dot(f_other - shared) > 0)
            return (E.ring == 0 ? std::string("outer ring")
                                : "hole " + std::to_string(E.ring - 1)) +
                   " folds back on itself";
          continue;
        }
      }
      if (SegmentsIntersect(E.a, E.b, F.a, F.b)) {
        std::ostringstream ss;
        ss << (E.ring == F.ring ? "ring " + std::to_string(E.ring) + " intersects itself"
                                : "rings " + std::to_string(E.ring) + " and " +
                                      std::to_string(F.ring) + " touch or cross")
           << " near (" << E.a.x() << ", " << E.a.y() << ")";
        return ss.str();
      }
    }
  }
  for (size_t h = 0; h < p.holes.size(); ++h) {
    if (!InsideRing(p.outer, p.holes[h][0]))
      return "hole " + std::to_string(h) + " is not inside the outer ring";
    for (size_t g = 0; g < p.holes.size(); ++g) {
      if (g != h && InsideRing(p.holes[g], p.holes[h][0]))
        return "hole " + std::to_string(h) + " lies inside hole " + std::to_string(g);
    }
  }
  return "";
}

std::vector<Polygon> OffsetAll(const Polygon& polygon, double delta_m, double arc_tolerance_m) {
  const Polygon p = Normalized(polygon);
  // Clipper's chords sag up to ~2x its ArcTolerance (measured: 21 um at 10 um, delta 2.25 mm),
  // so ask for 0.4x to honour the documented bound.
  cl::ClipperOffset offset(2.0, 0.4 * std::max(arc_tolerance_m, 1e-9) * kScale);
  offset.AddPaths(ToPaths(p), cl::jtRound, cl::etClosedPolygon);
  cl::PolyTree tree;
  offset.Execute(tree, delta_m * kScale);
  std::vector<Polygon> out;
  CollectPolygons(tree, out);
  return SortedByArea(std::move(out));
}

Polygon Offset(const Polygon& polygon, double delta_m, double arc_tolerance_m) {
  std::vector<Polygon> all = OffsetAll(polygon, delta_m, arc_tolerance_m);
  if (all.empty()) return Polygon{};
  return all.front();
}

namespace {

void DouglasPeucker(const Ring& r, size_t i, size_t j, double tol, std::vector<bool>& keep) {
  // Points strictly between i and j (indices modulo n, j after i).
  const size_t n = r.size();
  double worst = -1;
  size_t at = i;
  for (size_t k = (i + 1) % n; k != j; k = (k + 1) % n) {
    const double d = PointSegmentDistance(r[k], r[i], r[j]);
    if (d > worst) worst = d, at = k;
  }
  if (worst > tol) {
    keep[at] = true;
    DouglasPeucker(r, i, at, tol, keep);
    DouglasPeucker(r, at, j, tol, keep);
  }
}

Ring SimplifiedRing(const Ring& r, double tol) {
  const size_t n = r.size();
  if (n <= 3) return r;
  // Anchors: point 0 and the point farthest from it.
  size_t far = 0;
  for (size_t k = 1; k < n; ++k)
    if ((r[k] - r[0]).squaredNorm() > (r[far] - r[0]).squaredNorm()) far = k;
  std::vector<bool> keep(n, false);
  keep[0] = keep[far] = true;
  DouglasPeucker(r, 0, far, tol, keep);
  DouglasPeucker(r, far, 0, tol, keep);
  Ring out;
  for (size_t k = 0; k < n; ++k)
    if (keep[k]) out.push_back(r[k]);
  return out;
}

}  // namespace

Polygon Simplified(const Polygon& polygon, double tolerance_m) {
  Polygon out;
  out.outer = SimplifiedRing(polygon.outer, tolerance_m);
  if (out.outer.size() < 3) out.outer = polygon.outer;
  for (const Ring& h : polygon.holes) {
    Ring s = SimplifiedRing(h, tolerance_m);
    out.holes.push_back(s.size() >= 3 ? s : h);
  }
  if (!ValidatePolygon(out).empty()) return polygon;
  return out;
}

std::vector<Polygon> Union(const std::vector<Polygon>& polygons) {
  return RunClipper(cl::ctUnion, polygons, {});
}

std::vector<Polygon> Difference(const std::vector<Polygon>& subject,
                                const std::vector<Polygon>& clips) {
  return RunClipper(cl::ctDifference, subject, clips);
}

std::vector<Polygon> Intersection(const std::vector<Polygon>& a, const std::vector<Polygon>& b) {
  return RunClipper(cl::ctIntersection, a, b);
}

std::vector<Eigen::Vector2d> PolygonVertices(const Polygon& polygon) {
  std::vector<V2> v(polygon.outer.begin(), polygon.outer.end());
  for (const Ring& h : polygon.holes) v.insert(v.end(), h.begin(), h.end());
  return v;
}

std::vector<Eigen::Vector3i> Triangulate(const Polygon& polygon) {
  const std::vector<V2> vertices = PolygonVertices(polygon);
  if (polygon.outer.size() < 3) throw InputError("polygon: the outer ring has fewer than 3 points");
  EarClipper clipper(vertices);
  // Index lists with the orientation fixed (outer CCW, holes CW) and exact duplicates dropped.
  auto ring_indices = [&](int first, int n, bool want_ccw) {
    std::vector<int> idx;
    for (int k = 0; k < n; ++k) {
      const int i = first + k;
      if (!idx.empty() && vertices[idx.back()] == vertices[i]) continue;
      idx.push_back(i);
    }
    while (idx.size() > 1 && vertices[idx.front()] == vertices[idx.back()]) idx.pop_back();
    Ring r;
    for (int i : idx) r.push_back(vertices[i]);
    if ((SignedArea(r) > 0) != want_ccw) std::reverse(idx.begin(), idx.end());
    return idx;
  };
  const int n_outer = static_cast<int>(polygon.outer.size());
  const std::vector<int> outer = ring_indices(0, n_outer, true);
  if (outer.size() < 3)
    throw InputError("polygon: the outer ring has fewer than 3 distinct points");
  const int outer_node = clipper.AddRing(outer);
  // Holes in order of decreasing max x, so that each bridge goes right to the outer ring or to
  // an already bridged hole.
  struct HoleStart {
    int node;
    double max_x;
  };
  std::vector<HoleStart> holes;
  int first = n_outer;
  for (const Ring& h : polygon.holes) {
    const int n = static_cast<int>(h.size());
    const std::vector<int> idx = ring_indices(first, n, false);
    first += n;
    if (idx.size() < 3) continue;
    double max_x = -std::numeric_limits<double>::infinity();
    for (int i : idx) max_x = std::max(max_x, vertices[i].x());
    holes.push_back({clipper.AddRing(idx), max_x});
  }
  std::stable_sort(holes.begin(), holes.end(),
                   [](const HoleStart& a, const HoleStart& b) { return a.max_x > b.max_x; });
  for (const HoleStart& h : holes) clipper.BridgeHole(h.node, outer_node);
  std::vector<Eigen::Vector3i> triangles;
  clipper.Run(outer_node, triangles);
  return triangles;
}

std::vector<Ring> ConvexPieces(const Polygon& polygon) {
  const std::vector<V2> vertices = PolygonVertices(polygon);
  const std::vector<Eigen::Vector3i> triangles = Triangulate(polygon);
  // Identify vertices by their coordinates (bridges duplicate none, but rings may touch).
  std::map<std::pair<double, double>, int> id_of;
  std::vector<V2> points;
  std::vector<int> id(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i) {
    auto key = std::make_pair(vertices[i].x(), vertices[i].y());
    auto it = id_of.find(key);
    if (it == id_of.end()) {
      it = id_of.emplace(key, static_cast<int>(points.size())).first;
      points.push_back(vertices[i]);
    }
    id[i] = it->second;
  }
  std::vector<std::vector<int>> pieces;
  for (const auto& t : triangles) pieces.push_back({id[t[0]], id[t[1]], id[t[2]]});
  std::vector<bool> alive(pieces.size(), true);
  // Directed edge -> piece.
  std::map<std::pair<int, int>, int> edge_piece;
  for (size_t k = 0; k < pieces.size(); ++k) {
    for (size_t j = 0; j < 3; ++j)
      edge_piece[{pieces[k][j], pieces[k][(j + 1) % 3]}] = static_cast<int>(k);
  }
  struct Diagonal {
    int u, v;
    double length;
  };
  std::vector<Diagonal> diagonals;
  for (const auto& [e, k] : edge_piece) {
    if (e.first < e.second && edge_piece.count({e.second, e.first})) {
      diagonals.push_back({e.first, e.second, (points[e.first] - points[e.second]).norm()});
    }
  }
  std::stable_sort(diagonals.begin(), diagonals.end(),
                   [](const Diagonal& a, const Diagonal& b) { return a.length > b.length; });
  auto convex_at = [&](int prev, int at, int next) {
    const V2& a = points[prev];
    const V2& b = points[at];
    const V2& c = points[next];
    const double cr = Cross(a, b, c);
    return cr >= -1e-9 * (b - a).norm() * (c - b).norm();
  };
  for (const Diagonal& d : diagonals) {
    auto ia = edge_piece.find({d.u, d.v});
    auto ib = edge_piece.find({d.v, d.u});
    if (ia == edge_piece.end() || ib == edge_piece.end()) continue;
    const int A = ia->second, B = ib->second;
    if (A == B || !alive[A] || !alive[B]) continue;
    const std::vector<int>& pa = pieces[A];
    const std::vector<int>& pb = pieces[B];
    const int na = static_cast<int>(pa.size()), nb = static_cast<int>(pb.size());
    // A holds u -> v, B holds v -> u.
    int au = -1, bv = -1;
    for (int j = 0; j < na; ++j)
      if (pa[j] == d.u && pa[(j + 1) % na] == d.v) au = j;
    for (int j = 0; j < nb; ++j)
      if (pb[j] == d.v && pb[(j + 1) % nb] == d.u) bv = j;
    if (au < 0 || bv < 0) continue;
    // Merged ring: A from v around to u, then B from u around to v (exclusive of both).
    std::vector<int> merged;
    for (int s = 1; s <= na; ++s) merged.push_back(pa[(au + s) % na]);  // v ... u
    for (int s = 2; s < nb; ++s) merged.push_back(pb[(bv + s) % nb]);   // after u ... before v
    const int n = static_cast<int>(merged.size());
    // merged[n_a - 1] is u, merged[0] is v.
    const int iu = na - 1;
    if (!convex_at(merged[(iu + n - 1) % n], merged[iu], merged[(iu + 1) % n])) continue;
    if (!convex_at(merged[n - 1], merged[0], merged[1])) continue;
    alive[B] = false;
    pieces[A] = merged;
    edge_piece.erase({d.u, d.v});
    edge_piece.erase({d.v, d.u});
    for (int j = 0; j < n; ++j) edge_piece[{merged[j], merged[(j + 1) % n]}] = A;
  }
  std::vector<Ring> out;
  for (size_t k = 0; k < pieces.size(); ++k) {
    if (!alive[k]) continue;
    // Drop collinear vertices.
    std::vector<int> ring = pieces[k];
    bool changed = true;
    while (changed && ring.size() > 3) {
      changed = false;
      for (size_t j = 0; j < ring.size() && ring.size() > 3; ++j) {
        const int a = ring[(j + ring.size() - 1) % ring.size()];
        const int b = ring[j];
        const int c = ring[(j + 1) % ring.size()];
        const double cr = Cross(points[a], points[b], points[c]);
        if (std::abs(cr) <=
            1e-9 * (points[b] - points[a]).norm() * (points[c] - points[b]).norm()) {
          ring.erase(ring.begin() + static_cast<long>(j));
          changed = true;
        }
      }
    }
    Ring r;
    for (int i : ring) r.push_back(points[i]);
    out.push_back(std::move(r));
  }
  return out;
}

bool IsConvex(const Ring& ring, double tolerance_m) {
  const size_t n = ring.size();
  if (n < 3) return false;
  if (SignedArea(ring) <= 0) return false;
  for (size_t i = 0; i < n; ++i) {
    const V2& a = ring[(i + n - 1) % n];
    const V2& b = ring[i];
    const V2& c = ring[(i + 1) % n];
    // Distance of b's turn: cross / |c - a| is b's distance to the chord, signed.
    const double chord = (c - a).norm();
    if (chord == 0) return false;
    if (Cross(a, b, c) / chord < -tolerance_m) return false;
  }
  // A convex ring turns once: the sum of exterior angles is 2 pi.
  double turn = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const V2 e1 = ring[i] - ring[(i + n - 1) % n];
    const V2 e2 = ring[(i + 1) % n] - ring[i];
    turn += std::atan2(e1.x() * e2.y() - e1.y() * e2.x(), e1.dot(e2));
  }
  return std::abs(turn - 2 * M_PI) < 1e-6;
}

bool Contains(const Polygon& polygon, const Eigen::Vector2d& point) {
  constexpr double kOnBoundary = 1e-12;
  if (RingBoundaryDistance(polygon.outer, point) <= kOnBoundary) return true;
  if (!InsideRing(polygon.outer, point)) return false;
  for (const Ring& h : polygon.holes) {
    if (RingBoundaryDistance(h, point) <= kOnBoundary) return true;
    if (InsideRing(h, point)) return false;
  }
  return true;
}

bool RingInside(const Ring& inner, const Polygon& outer) {
  for (const V2& p : inner)
    if (!Contains(outer, p)) return false;
  std::vector<const Ring*> rings{&outer.outer};
  for (const Ring& h : outer.holes) rings.push_back(&h);
  for (size_t i = 0; i < inner.size(); ++i) {
    const V2& a = inner[i];
    const V2& b = inner[(i + 1) % inner.size()];
    // Midpoints of edges must be inside too (an edge can leave and re-enter between vertices
    // only by crossing, which is checked below, or by running along a reflex boundary).
    if (!Contains(outer, 0.5 * (a + b))) return false;
    for (const Ring* r : rings) {
      for (size_t j = 0; j < r->size(); ++j) {
        if (SegmentsCross(a, b, (*r)[j], (*r)[(j + 1) % r->size()])) return false;
      }
    }
  }
  // A hole of `outer` wholly inside `inner` means `inner` covers a part that is not in `outer`.
  for (const Ring& h : outer.holes) {
    if (!h.empty() && InsideRing(inner, h[0]) && RingBoundaryDistance(inner, h[0]) > 1e-12)
      return false;
  }
  return true;
}

double DistanceToBoundary(const Polygon& polygon, const Eigen::Vector2d& point) {
  double d = RingBoundaryDistance(polygon.outer, point);
  for (const Ring& h : polygon.holes) d = std::min(d, RingBoundaryDistance(h, point));
  return d;
}

Ring Transformed(const Ring& ring, const Eigen::Isometry2d& X) {
  Ring out;
  out.reserve(ring.size());
  for (const V2& p : ring) out.push_back(X * p);
  return out;
}

Polygon Transformed(const Polygon& polygon, const Eigen::Isometry2d& X) {
  Polygon out;
  out.outer = Transformed(polygon.outer, X);
  for (const Ring& h : polygon.holes) out.holes.push_back(Transformed(h, X));
  return out;
}

Eigen::Isometry2d Pose2(double x, double y, double yaw) {
  Eigen::Isometry2d X = Eigen::Isometry2d::Identity();
  X.linear() = Eigen::Rotation2Dd(yaw).toRotationMatrix();
  X.translation() = V2(x, y);
  return X;
}

Eigen::AlignedBox2d Bounds(const Polygon& polygon) {
  Eigen::AlignedBox2d box;
  for (const V2& p : polygon.outer) box.extend(p);
  return box;
}

AreaMoments RingMoments(const Ring& ring, const Eigen::Vector2d& origin) {
  AreaMoments m;
  const size_t n = ring.size();
  for (size_t i = 0; i < n; ++i) {
    const V2 p = ring[i] - origin, q = ring[(i + 1) % n] - origin;
    const double c = p.x() * q.y() - q.x() * p.y();
    m.m00 += c;
    m.m10 += c * (p.x() + q.x());
    m.m01 += c * (p.y() + q.y());
    m.m20 += c * (p.x() * p.x() + p.x() * q.x() + q.x() * q.x());
    m.m02 += c * (p.y() * p.y() + p.y() * q.y() + q.y() * q.y());
    m.m11 += c * (2 * p.x() * p.y() + p.x() * q.y() + q.x() * p.y() + 2 * q.x() * q.y());
  }
  m.m00 /= 2;
  m.m10 /= 6;
  m.m01 /= 6;
  m.m20 /= 12;
  m.m02 /= 12;
  m.m11 /= 24;
  return m;
}

// Its own absolute-coordinate sums, not RingMoments: a round part's axis (No.1's ring) is set by
// the last bits of these sums, and `kittwin validate` prints the width across it.
PrincipalAxes ComputePrincipalAxes(const Polygon& polygon) {
  const Polygon p = Normalized(polygon);
  double A = 0, Sx = 0, Sy = 0, Sxx = 0, Syy = 0, Sxy = 0;
  auto add = [&](const Ring& ring) {
    const size_t n = ring.size();
    for (size_t i = 0; i < n; ++i) {
      const double x0 = ring[i].x(), y0 = ring[i].y();
      const double x1 = ring[(i + 1) % n].x(), y1 = ring[(i + 1) % n].y();
      const double c = x0 * y1 - x1 * y0;
      A += c / 2;
      Sx += (x0 + x1) * c / 6;
      Sy += (y0 + y1) * c / 6;
      Sxx += (x0 * x0 + x0 * x1 + x1 * x1) * c / 12;
      Syy += (y0 * y0 + y0 * y1 + y1 * y1) * c / 12;
      Sxy += (x0 * y1 + 2 * x0 * y0 + 2 * x1 * y1 + x1 * y0) * c / 24;
    }
  };
  add(p.outer);
  for (const Ring& h : p.holes) add(h);
  PrincipalAxes axes;
  KITTWIN_DEMAND_MSG(A > 0, "ComputePrincipalAxes of a polygon without area");
  axes.centroid = V2(Sx / A, Sy / A);
  const double cxx = Sxx - A * axes.centroid.x() * axes.centroid.x();
  const double cyy = Syy - A * axes.centroid.y() * axes.centroid.y();
  const double cxy = Sxy - A * axes.centroid.x() * axes.centroid.y();
  axes.major_angle_rad = 0.5 * std::atan2(2 * cxy, cxx - cyy);
  const V2 major(std::cos(axes.major_angle_rad), std::sin(axes.major_angle_rad));
  const V2 minor(-major.y(), major.x());
  double lo1 = 1e300, hi1 = -1e300, lo2 = 1e300, hi2 = -1e300;
  for (const V2& q : p.outer) {
    const double a = (q - axes.centroid).dot(major);
    const double b = (q - axes.centroid).dot(minor);
    lo1 = std::min(lo1, a), hi1 = std::max(hi1, a);
    lo2 = std::min(lo2, b), hi2 = std::max(hi2, b);
  }
  axes.major_width_m = hi1 - lo1;
  axes.minor_width_m = hi2 - lo2;
  return axes;
}

Ring ConvexHull(const std::vector<Eigen::Vector2d>& input) {
  std::vector<V2> pts = input;
  std::sort(pts.begin(), pts.end(), [](const V2& a, const V2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  Ring hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

Ring GrowMitred(const Ring& ring, double margin_m, double min_cos) {
  if (ring.size() < 3) return ring;
  Ring out;
  const size_t n = ring.size();
  for (size_t i = 0; i < n; ++i) {
    const V2& prev = ring[(i + n - 1) % n];
    const V2& cur = ring[i];
    const V2& next = ring[(i + 1) % n];
    // Outward normals of the two edges (CCW ring: outward = edge direction turned clockwise).
    const V2 e1 = (cur - prev).normalized(), e2 = (next - cur).normalized();
    const V2 n1(e1.y(), -e1.x()), n2(e2.y(), -e2.x());
    V2 bis = n1 + n2;
    const double len = bis.norm();
    if (len < 1e-12) {
      out.push_back(cur + margin_m * n1);
      continue;
    }
    bis /= len;
    const double c = std::max(min_cos, bis.dot(n1));
    out.push_back(cur + bis * (margin_m / c));
  }
  return out;
}

double MinAreaRectangleYaw(const Polygon& polygon) {
  const Ring hull = ConvexHull(polygon.outer);
  double best_area = std::numeric_limits<double>::infinity();
  double best_yaw = 0.0;
  for (size_t i = 0; i < hull.size(); ++i) {
    const V2 e = hull[(i + 1) % hull.size()] - hull[i];
    double yaw = -std::atan2(e.y(), e.x());
    yaw = std::fmod(yaw, M_PI / 2);
    if (yaw < 0) yaw += M_PI / 2;
    if (yaw >= M_PI / 2 - 1e-12) yaw = 0.0;
    const Eigen::Rotation2Dd R(yaw);
    Eigen::AlignedBox2d box;
    for (const V2& p : hull) box.extend(R * p);
    const double area = box.sizes().prod();
    if (area < best_area - 1e-15) {
      best_area = area;
      best_yaw = yaw;
    }
  }
  return best_yaw;
}

namespace {

// True if every vertex of `a` lies within tol of b's boundary and every vertex of b of a's.
bool RingsCoincide(const Ring& a, const Ring& b, double tol) {
  for (const V2& p : a)
    if (RingBoundaryDistance(b, p) > tol) return false;
  for (const V2& p : b)
    if (RingBoundaryDistance(a, p) > tol) return false;
  return true;
}

// True if turning `p` by `angle` about `c` maps its outer ring onto itself and every hole onto
// some hole, within tol.
bool TurnMapsOntoItself(const Polygon& p, const V2& c, double angle, double tol) {
  const Eigen::Isometry2d X =
      Eigen::Translation2d(c) * Eigen::Rotation2Dd(angle) * Eigen::Translation2d(-c);
  if (!RingsCoincide(Transformed(p.outer, X), p.outer, tol)) return false;
  for (const Ring& h : p.holes) {
    const Ring turned = Transformed(h, X);
    bool found = false;
    for (const Ring& other : p.holes) found = found || RingsCoincide(turned, other, tol);
    if (!found) return false;
  }
  return true;
}

// True if every ring lies in an annulus about c no wider than tol (so each ray from c crosses it
// within tol of where it crosses any turned copy).
bool RingsRoundAbout(const Polygon& p, const V2& c, double tol) {
  auto round = [&](const Ring& ring) {
    double hi = 0;
    for (const V2& q : ring) hi = std::max(hi, (q - c).norm());
    return hi - RingBoundaryDistance(ring, c) <= tol && Contains(Polygon{ring, {}}, c);
  };
  if (!round(p.outer)) return false;
  for (const Ring& h : p.holes)
    if (!round(h)) return false;
  return true;
}

}  // namespace

int RotationalSymmetryOrder(const Polygon& outline, double tol_m) {
  if (!(tol_m >= 0)) {
    std::ostringstream ss;
    ss << "RotationalSymmetryOrder: tolerance " << tol_m << " m is negative";
    throw InputError(ss.str());
  }
  if (outline.outer.size() < 3 || Area(outline) <= 0)
    throw InputError("RotationalSymmetryOrder: the outline has no area");
  const V2 c = Centroid(outline);
  if (RingsRoundAbout(outline, c, tol_m)) return 0;
  for (int n = kMaxSymmetryOrder; n >= 2; --n)
    if (TurnMapsOntoItself(outline, c, 2 * M_PI / n, tol_m)) return n;
  return 1;
}

double AngleModuloSymmetry(double angle_rad, int order) {
  if (order < 0) {
    std::ostringstream ss;
    ss << "AngleModuloSymmetry: symmetry order " << order << " is negative";
    throw InputError(ss.str());
  }
  if (order == 0) return 0.0;
  return std::remainder(angle_rad, 2 * M_PI / order);
}

}  // namespace kittwin::geometry
