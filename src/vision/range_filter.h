// Stage 1 of the paper's pipeline: the range filter on the point cloud. Drops pixels with no
// data, points nearer than near_cut_m to the sensor (the gripper in view) and points more than
// beyond_first_m beyond the first (nearest) object. Range = distance along the pixel's ray, m.
#pragma once

#include <opencv2/core/mat.hpp>

#include "common/depth_frame.h"
#include "common/params.h"

namespace kittwin::vision {

class RangeFilter {
 public:
  struct Params {
    double near_cut_m = 0.55;      // paper: 55 cm (the gripper)
    double beyond_first_m = 0.15;  // paper: 15 cm beyond the first detected object
    int first_object_pixels = 40;  // the first object = the nearest range that many pixels reach
    /// Declared keys: near_cut_m, beyond_first_m, first_object_pixels.
    static Params Read(const ParamSet& p);
  };

  struct Result {
    cv::Mat1b keep;                  // 255 where the point survives
    double first_range_m = 0;        // range of the first object (0 if nothing beyond the near cut)
    int kept = 0;                    // number of kept pixels
    double near_mm = 0, far_mm = 0;  // the kept range interval, mm
  };

  /// 255 where depth_mm (CV_16UC1) is non-zero and its range lies in [near_mm, far_mm].
  static cv::Mat1b InRange(const cv::Mat& depth_mm, const CameraIntrinsics& K, double near_mm,
                           double far_mm);
  /// The same into `keep` (reusing its buffer when it has the frame's size).
  static void InRange(const cv::Mat& depth_mm, const CameraIntrinsics& K, double near_mm,
                      double far_mm, cv::Mat1b& keep);

  RangeFilter() = default;
  explicit RangeFilter(Params p) : p_(p) {}
  /// `depth_mm` CV_16UC1 of the frame's size.
  Result Apply(const cv::Mat& depth_mm, const CameraIntrinsics& K) const;
  /// The same into `r`, reusing its keep buffer (the pipeline's per-thread result: no fresh
  /// frame-sized allocation, which this machine page-faults afresh every frame).
  void Apply(const cv::Mat& depth_mm, const CameraIntrinsics& K, Result& r) const;
  const Params& params() const { return p_; }

 private:
  Params p_;
};

}  // namespace kittwin::vision
