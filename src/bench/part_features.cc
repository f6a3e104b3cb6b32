#include "bench/part_features.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "geometry/polygon_ops.h"
#include "vision/matcher.h"

namespace kittwin::bench {

namespace {

void RequireArea(const geometry::Polygon& footprint) {
  if (footprint.outer.size() < 3 || geometry::Area(footprint) <= 0) {
    throw InputError("part features: a footprint without area");
  }
}

std::vector<cv::Point2f> ContourMm(const geometry::Ring& ring) {
  std::vector<cv::Point2f> c;
  c.reserve(ring.size());
  for (const auto& p : ring) {
    c.emplace_back(static_cast<float>(p.x() * 1000.0), static_cast<float>(p.y() * 1000.0));
  }
  return c;
}

}  // namespace

double LargestExtent(const geometry::Polygon& footprint) {
  RequireArea(footprint);
  const geometry::Ring hull = geometry::ConvexHull(footprint.outer);
  double best = 0;
  for (size_t i = 0; i < hull.size(); ++i) {
    for (size_t j = i + 1; j < hull.size(); ++j) best = std::max(best, (hull[i] - hull[j]).norm());
  }
  return best;
}

double ThinWidth(const geometry::Polygon& footprint) {
  RequireArea(footprint);
  return geometry::ComputePrincipalAxes(footprint).minor_width_m;
}

double Concavity(const geometry::Polygon& footprint) {
  RequireArea(footprint);
  const double hull = std::abs(geometry::SignedArea(geometry::ConvexHull(footprint.outer)));
  return hull > 0 ? std::clamp(1.0 - geometry::Area(footprint) / hull, 0.0, 1.0) : 0.0;
}

int SymmetryOrder(const geometry::Polygon& footprint) {
  RequireArea(footprint);
  return geometry::RotationalSymmetryOrder(footprint, kSymmetryTolerance_m);
}

bool NearDuplicatePair(const geometry::Polygon& a, const geometry::Polygon& b) {
  RequireArea(a);
  RequireArea(b);
  const double area_a = geometry::Area(a), area_b = geometry::Area(b);
  if (std::abs(area_a - area_b) > kDuplicateAreaFraction * std::max(area_a, area_b)) return false;
  const double hu = vision::HuDistance(vision::ContourHu(ContourMm(a.outer)),
                                       vision::ContourHu(ContourMm(b.outer)), 1);
  return hu <= kDuplicateHuDistance;
}

std::vector<bool> NearDuplicates(const std::vector<geometry::Polygon>& footprints) {
  std::vector<bool> dup(footprints.size(), false);
  for (size_t i = 0; i < footprints.size(); ++i) {
    for (size_t j = i + 1; j < footprints.size(); ++j) {
      if (NearDuplicatePair(footprints[i], footprints[j])) dup[i] = dup[j] = true;
    }
  }
  return dup;
}

std::vector<PartFeatures> SetFeatures(const std::vector<PartShape>& parts) {
  std::vector<geometry::Polygon> footprints;
  for (const auto& p : parts) footprints.push_back(p.footprint);
  const std::vector<bool> dup = NearDuplicates(footprints);
  std::vector<PartFeatures> out;
  for (size_t i = 0; i < parts.size(); ++i) {
    PartFeatures f;
    f.name = parts[i].name;
    f.family = parts[i].family;
    f.size_m = LargestExtent(parts[i].footprint);
    f.thin_m = ThinWidth(parts[i].footprint);
    f.concavity = Concavity(parts[i].footprint);
    f.symmetry_order = SymmetryOrder(parts[i].footprint);
    f.height_m = parts[i].height_m;
    f.near_duplicate = dup[i];
    out.push_back(f);
  }
  return out;
}

}  // namespace kittwin::bench
