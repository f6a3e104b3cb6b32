// Value types the vision pipeline returns: detections (a part outline or a pocket outline seen in
// one frame), rejected candidates with the named rule that dropped them, matches with costs.
// Pixels are OpenCV image coordinates (u right, v down); world points are metres in frame W.
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core/types.hpp>
#include <string>
#include <vector>

namespace kittwin::vision {

/// What a detection pass looks for: raised regions (parts on the table) or sunk regions
/// (pockets in the box plate).
enum class ViewKind { kObjects, kHoles };

const char* ToString(ViewKind view);  // "objects" / "holes"

struct Detection {
  int id = -1;
  ViewKind view = ViewKind::kObjects;
  std::vector<cv::Point> contour;          // refined outline, pixels, closed (last != first)
  std::vector<Eigen::Vector3d> contour_W;  // the outline's pixels on the feature plane, W, m
  // The outline's holes (a part's through-hole, a pocket's pin) on the same plane, W, m. The
  // area, moments and axis are the outer outline's alone.
  std::vector<std::vector<Eigen::Vector3d>> inner_W;
  cv::Point2d centroid_px;                 // from the contour's image moments
  Eigen::Vector3d centroid_W = Eigen::Vector3d::Zero();  // centroid_px back-projected, W, m
  double plane_z_W = 0;   // height of the feature plane (part top / plate top), W, m
  double step_m = 0;      // height inside minus height around the region, m (>0 raised)
  double area_m2 = 0;     // metric area of contour_W (table plane), m^2
  double perimeter_m = 0;
  double angle_rad = 0;   // principal axis angle in the W xy plane, (-pi/2, pi/2]
  bool has_axis = false;  // false for near-circular outlines: angle_rad is then 0
  double axis_ratio = 1;  // minor/major second-moment eigenvalue ratio, 0..1
  std::array<double, 7> hu{};  // Hu moments of contour_W (xy, mm)
};

/// A candidate contour the analysis dropped, with the rule's name (see contour_analysis.h).
struct Rejection {
  ViewKind view = ViewKind::kObjects;
  std::vector<cv::Point> contour;
  std::string rule;
  std::string detail;
};

/// One object-hole pair's cost terms. `cost` = hu_distance + area_weight * area_term.
struct PairCost {
  int object = -1, hole = -1;  // Detection ids
  double hu_distance = 0;      // cv::matchShapes distance
  double area_ratio = 0;       // hole area / object area
  bool area_ok = false;        // inside the area filter
  double fit_rms_m = -1;       // global mode with fit_weight: the outlines' fit (matcher.h; else -1)
  double cost = 0;
};

struct Match {
  int object = -1, hole = -1;  // Detection ids
  double cost = 0;
};

struct MatchResult {
  std::vector<Match> matches;   // one-to-one; objects without a feasible hole are left out
  std::vector<PairCost> pairs;  // every object x hole pair, row-major by object then hole
};

}  // namespace kittwin::vision
