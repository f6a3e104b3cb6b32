// Stage 2: Canny edges on the depth image and dilation-erosion cleaning. Canny runs on the
// Sobel gradient of depth in millimetres (no 8-bit rescaling, so thresholds are depth steps in
// mm per pixel, independent of range). No-data pixels are first filled with the farthest depth
// within fill_px (projector shadows lie on the far side of a step: filling them from the near
// side would grow the part), then a median filter smooths noise.
// Only edges at points that survived the range filter are kept.
#pragma once

#include <functional>
#include <opencv2/core/mat.hpp>

#include "common/params.h"

namespace kittwin::vision {

class EdgeDetector {
 public:
  struct Params {
    double canny_low_mm = 4.0;   // hysteresis low threshold: depth step per pixel, mm
    double canny_high_mm = 8.0;  // high threshold, mm
    int median_px = 5;           // median filter aperture before the gradient: 1 (off), 3, 5
    int fill_px = 6;             // no-data pixels take the farthest depth within this radius
    int clean_kernel_px = 5;     // dilation-erosion kernel size (odd); 1 = no cleaning
    int clean_iterations = 1;
    int keep_margin_px = 2;  // an edge within this many px of a kept point is kept
    /// Declared keys: canny_low_mm, canny_high_mm, median_px, fill_px,
    /// clean_kernel_px, clean_iterations, keep_margin_px.
    static Params Read(const ParamSet& p);
  };

  struct Result {
    cv::Mat1w depth_filled;  // no-data filled (0 where still unknown) and median-smoothed, mm
    cv::Mat1b raw;           // Canny output (Fig. 4 left)
    cv::Mat1b cleaned;       // after dilation-erosion (Fig. 4 right)
    cv::Mat1b kept;          // cleaned edges at points kept by the range filter (Fig. 5 right)
  };

  EdgeDetector() = default;
  explicit EdgeDetector(Params p) : p_(p) {}
  /// depth_mm CV_16UC1; keep CV_8UC1 from RangeFilter of the same size. If `keep_of_filled` is
  /// given, edges are kept where it passes the filled depth instead (so an edge along a shadow
  /// or a dropout, whose pixels have no data, survives when its filled depth is in range).
  Result Apply(const cv::Mat& depth_mm, const cv::Mat1b& keep,
               const std::function<cv::Mat1b(const cv::Mat1w&)>& keep_of_filled = {}) const;
  /// The same into `r`, reusing its buffers when they have the frame's size (the pipeline's
  /// per-thread result: no fresh frame-sized allocation per frame).
  void Apply(const cv::Mat& depth_mm, const cv::Mat1b& keep,
             const std::function<cv::Mat1b(const cv::Mat1w&)>& keep_of_filled, Result& r) const;
  const Params& params() const { return p_; }

 private:
  Params p_;
};

/// The 3x3 Sobel derivatives of a depth image as the detector takes them: exactly
/// depth.convertTo(d16, CV_16S) then cv::Sobel(d16, dx|dy, CV_16S, 1, 0 | 0, 1, 3) (integer
/// kernels on 16-bit values: OpenCV's float sums are exact, then saturated), in one pass.
void Sobel3OfDepth(const cv::Mat1w& depth, cv::Mat1s& dx, cv::Mat1s& dy);

}  // namespace kittwin::vision
