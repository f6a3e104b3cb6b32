// Stage 4: per candidate contour, the metric description (outline on the feature plane in W,
// metric area, centroid from image moments back-projected through the plane's depth and X_WC,
// Hu moments, principal axis) and the rejection of spurious contours. Each rule has a name that
// appears in Rejection::rule and the debug pictures, applied in this order:
//   "border"      the region or its outline reaches the image border (table edge, cut-off part)
//   "no_data"     fewer than min_samples valid heights inside or around the region
//   "filtered"    less than min_kept_fraction of the bands survived the range filter (gripper)
//   "wrong_step"  not raised (objects view) / not sunk (holes view) by at least min_step_m
//   "occluded"    more than max_occluded_fraction of the outer band is covered by something the
//                 range filter dropped above the feature (the arm or gripper in view): its
//                 outline would follow the occluder and its centroid be off
//   "not_closed"  no refined outline could be traced
//   "too_small"   metric area below min_area_m2;  "too_large"  above max_area_m2
//   "thin"        minor extent below min_width_m (slivers between edges)
//   "duplicate"   its centroid lies inside an already accepted, larger outline of the same view
#pragma once

#include <vector>

#include "common/depth_frame.h"
#include "common/params.h"
#include "vision/contour_finder.h"
#include "vision/detection.h"
#include "vision/pca.h"

namespace kittwin::vision {

class ContourAnalysis {
 public:
  struct Params {
    int border_px = 2;
    int min_samples = 8;
    double min_kept_fraction = 0.5;
    double max_occluded_fraction = 0.03;
    double min_step_m = 0.006;
    double min_area_m2 = 3e-4;   // 17 x 17 mm
    double max_area_m2 = 0.02;   // 141 x 141 mm
    double min_width_m = 0.008;
    bool half_pixel_correction = true;  // add perimeter x half a pixel to the traced area
    /// Declared keys: border_px, min_samples, min_kept_fraction, max_occluded_fraction,
    /// min_step_m (shared with the contour finder), min_area_m2, max_area_m2, min_width_m,
    /// half_pixel_correction.
    static Params Read(const ParamSet& p);
  };

  struct Result {
    std::vector<Detection> detections;
    std::vector<Rejection> rejected;
  };

  ContourAnalysis() = default;
  ContourAnalysis(Params p, Pca pca) : p_(p), pca_(pca) {}

  /// Ids are given in order from first_id.
  Result Analyse(const std::vector<Candidate>& candidates, const CameraIntrinsics& K,
                 const Pose& X_WC, ViewKind view, int first_id = 0) const;

  /// Metric description of one traced outline on the plane z = plane_z_W (no rules applied).
  Detection Describe(const std::vector<cv::Point>& outline, const CameraIntrinsics& K,
                     const Pose& X_WC, ViewKind view, double plane_z_W) const;

  const Params& params() const { return p_; }

 private:
  Params p_;
  Pca pca_;
};

/// Hu moments of a polygon in W xy (computed in mm).
std::array<double, 7> HuMoments(const std::vector<Eigen::Vector3d>& contour_W);

/// Shoelace area (m^2, positive) of a polygon's xy.
double PolygonArea(const std::vector<Eigen::Vector3d>& contour_W);

}  // namespace kittwin::vision
