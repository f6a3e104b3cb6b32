// The features of a part's footprint that a suite's rates are binned by (docs/benchmark.md,
// Suites of generated sets): size, thinness, concavity, rotational symmetry order, height, and
// whether another part of its set is a near duplicate (area and Hu moments nearly tie, the case
// the matcher confuses). Metres in, metres out; InputError for a footprint without area.
#pragma once

#include <string>
#include <vector>

#include "geometry/polygon.h"

namespace kittwin::bench {

/// Largest distance (m) between two points of the outer ring (its convex hull's diameter).
double LargestExtent(const geometry::Polygon& footprint);

/// Width (m) across the principal (major) axis of the area: what the hand closes across.
double ThinWidth(const geometry::Polygon& footprint);

/// 1 - area / area of the outer ring's convex hull (holes count as missing area): 0 for a convex
/// part, towards 1 for a thin crooked one.
double Concavity(const geometry::Polygon& footprint);

/// Tolerance (m) of the symmetry order: a turned outline within 0.5 mm of itself counts (the
/// scene loader's roundness check's).
inline constexpr double kSymmetryTolerance_m = 0.0005;

/// geometry::RotationalSymmetryOrder at kSymmetryTolerance_m (0: continuous, a cylinder).
int SymmetryOrder(const geometry::Polygon& footprint);

/// Near duplicates: two parts whose areas differ by at most kDuplicateAreaFraction of the larger
/// and whose Hu distance (vision::HuDistance, method I1, on the outlines in mm) is at most
/// kDuplicateHuDistance.
inline constexpr double kDuplicateAreaFraction = 0.05;
inline constexpr double kDuplicateHuDistance = 0.05;
bool NearDuplicatePair(const geometry::Polygon& a, const geometry::Polygon& b);

/// For each footprint of a set: whether another one of the set is its near duplicate.
std::vector<bool> NearDuplicates(const std::vector<geometry::Polygon>& footprints);

/// Everything a suite records of one part.
struct PartFeatures {
  std::string name;
  std::string family;  // "" when the entry has none
  double size_m = 0, thin_m = 0, concavity = 0, height_m = 0;
  int symmetry_order = 1;
  bool near_duplicate = false;
};

/// The features of a set's parts (footprints, heights, names and families in step).
struct PartShape {
  std::string name, family;
  geometry::Polygon footprint;
  double height_m = 0;
};
std::vector<PartFeatures> SetFeatures(const std::vector<PartShape>& parts);

}  // namespace kittwin::bench
