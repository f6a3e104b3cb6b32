#include "physics/prism_shapes.h"

#include <cmath>

namespace kittwin::physics {

namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double RingArea(const geometry::Ring& r) {
  double a = 0.0;
  for (size_t i = 0; i < r.size(); ++i) a += Cross(r[i], r[(i + 1) % r.size()]);
  return 0.5 * a;
}

// Keeps the part of the convex `poly` left of the directed line through `p` along `dir`.
geometry::Ring ClipLeft(const geometry::Ring& poly, const Eigen::Vector2d& p,
                        const Eigen::Vector2d& dir) {
  geometry::Ring out;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % n];
    const double sa = Cross(dir, a - p), sb = Cross(dir, b - p);
    if (sa >= 0) out.push_back(a);
    if ((sa >= 0) != (sb >= 0)) out.push_back(a + (b - a) * (sa / (sa - sb)));
  }
  return out;
}

}  // namespace

geometry::Ring ShrinkConvexRing(const geometry::Ring& ring, double d) {
  geometry::Ring poly = ring;
  const size_t n = ring.size();
  if (n < 3) return {};
  for (size_t i = 0; i < n && !poly.empty(); ++i) {
    const Eigen::Vector2d a = ring[i], b = ring[(i + 1) % n];
    const Eigen::Vector2d dir = b - a;
    const double len = dir.norm();
    if (len < 1e-12) continue;
    const Eigen::Vector2d inward(-dir.y() / len, dir.x() / len);  // left of a CCW edge
    poly = ClipLeft(poly, a + d * inward, dir);
  }
  // Drop near-duplicate vertices left by clipping.
  geometry::Ring clean;
  for (const auto& v : poly)
    if (clean.empty() || (v - clean.back()).norm() > 1e-9) clean.push_back(v);
  while (clean.size() > 1 && (clean.front() - clean.back()).norm() <= 1e-9) clean.pop_back();
  if (clean.size() < 3 || RingArea(clean) < 1e-12) return {};
  return clean;
}

std::unique_ptr<btConvexHullShape> MakePrismHull(const geometry::ConvexPrism& prism,
                                                 double margin_m) {
  double m = margin_m;
  geometry::Ring shrunk;
  for (int attempt = 0; attempt < 12; ++attempt, m *= 0.5) {
    if (prism.z_max - prism.z_min <= 2.5 * m) continue;
    shrunk = ShrinkConvexRing(prism.outline, m);
    if (!shrunk.empty()) break;
  }
  if (shrunk.empty()) {  // degenerate prism: keep its own points with a tiny margin
    m = 1e-6;
    shrunk = prism.outline;
  }
  auto hull = std::make_unique<btConvexHullShape>();
  hull->setMargin(m);  // before the points and the AABB: the default 40 mm must never be cached
  for (const auto& v : shrunk) {
    hull->addPoint(btVector3(v.x(), v.y(), prism.z_min + m), false);
    hull->addPoint(btVector3(v.x(), v.y(), prism.z_max - m), false);
  }
  hull->recalcLocalAabb();
  return hull;
}

MassProperties PrismMassProperties(const std::vector<geometry::ConvexPrism>& pieces,
                                   double mass_kg) {
  // Integrals over the union: V, int x, int x x^T (about the origin).
  double V = 0.0;
  Eigen::Vector3d S1 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d S2 = Eigen::Matrix3d::Zero();
  for (const auto& p : pieces) {
    const auto& r = p.outline;
    double A = 0, Sx = 0, Sy = 0, Sxx = 0, Syy = 0, Sxy = 0;  // polygon area moments
    for (size_t i = 0; i < r.size(); ++i) {
      const auto& a = r[i];
      const auto& b = r[(i + 1) % r.size()];
      const double c = Cross(a, b);
      A += c / 2;
      Sx += c * (a.x() + b.x()) / 6;
      Sy += c * (a.y() + b.y()) / 6;
      Sxx += c * (a.x() * a.x() + a.x() * b.x() + b.x() * b.x()) / 12;
      Syy += c * (a.y() * a.y() + a.y() * b.y() + b.y() * b.y()) / 12;
      Sxy += c * (a.x() * b.y() + 2 * a.x() * a.y() + 2 * b.x() * b.y() + b.x() * a.y()) / 24;
    }
    const double z0 = p.z_min, z1 = p.z_max, h = z1 - z0;
    const double Iz = (z1 * z1 - z0 * z0) / 2, Izz = (z1 * z1 * z1 - z0 * z0 * z0) / 3;
    V += A * h;
    S1 += Eigen::Vector3d(Sx * h, Sy * h, A * Iz);
    Eigen::Matrix3d M;
    M << Sxx * h, Sxy * h, Sx * Iz,  //
        Sxy * h, Syy * h, Sy * Iz,   //
        Sx * Iz, Sy * Iz, A * Izz;
    S2 += M;
  }
  MassProperties mp;
  mp.mass_kg = mass_kg;
  mp.volume_m3 = V;
  if (V <= 0) return mp;
  const double rho = mass_kg / V;
  mp.p_com = S1 / V;
  // Second moment about the centre of mass, then inertia = tr(C) I - C.
  const Eigen::Matrix3d C = rho * (S2 - V * mp.p_com * mp.p_com.transpose());
  mp.inertia = C.trace() * Eigen::Matrix3d::Identity() - C;
  return mp;
}

}  // namespace kittwin::physics
