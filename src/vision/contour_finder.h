// Stage 3: contours by Suzuki's border following (cv::findContours, RETR_CCOMP) on the kept edge
// image. Every region the edges enclose (a hole in an edge component) is a candidate; its height
// inside and around it (world z, median of bands just inside and just outside the edges) tells a
// raised region (a part: the "objects" view) from a sunk one (a pocket: the "holes" view). A
// candidate of the view's kind gets a refined outline: the pixels above (objects) or below
// (holes) a threshold near the feature's top, traced with cv::findContours. Rules that drop
// candidates live in ContourAnalysis; this stage only measures. The refined outline keeps its
// holes (RETR_CCOMP): the inner outlines of a part with a through-hole, or of a pocket's pin.
#pragma once

#include <opencv2/core/mat.hpp>
#include <vector>

#include "common/depth_frame.h"
#include "common/params.h"
#include "vision/detection.h"

namespace kittwin::vision {

struct Candidate {
  std::vector<cv::Point> region;   // boundary of the region the edges enclose, pixels
  std::vector<cv::Point> outline;  // refined outline (empty when not refined), pixels
  // Holes of the refined outline of at least min_region_px pixels (what the feature's top
  // encloses and does not reach: a part's through-hole, a pin standing in a pocket), pixels.
  std::vector<std::vector<cv::Point>> inner;
  double h_in = 0, h_out = 0;      // median world height just inside / just outside, m
  int n_in = 0, n_out = 0;         // valid kept samples in the two bands
  double kept_in = 0, kept_out = 0;  // fraction of band pixels that survived the range filter
  double occluded = 0;  // fraction of the outer band covered by something filtered out above the
                        // feature (the arm or gripper nearer than the near cut)
  bool refined = false;
  bool touches_border = false;  // the region reaches the image border (not measured)
  double step() const { return h_in - h_out; }
};

class ContourFinder {
 public:
  struct Params {
    int band_px = 3;             // width of the inner and outer sampling bands, px
    int gap_px = 3;              // the outer band starts this far outside the region, px
    int refine_reach_px = 8;     // refined outline stays within this distance of the region, px
    double refine_margin_m = 0.004;  // threshold this far below the top (objects) / plate (holes)
    double min_step_m = 0.006;   // |h_in - h_out| below this: not a part or pocket (not refined)
    int min_region_px = 20;      // regions with fewer pixels (area) are ignored as noise
    double occluder_margin_m = 0.03;  // outer-band pixels this far above the feature that the
                                      // range filter dropped count as occluded
    /// Declared keys: band_px, gap_px, refine_reach_px, refine_margin_m, min_step_m,
    /// min_region_px, occluder_margin_m.
    static Params Read(const ParamSet& p);
  };

  ContourFinder() = default;
  explicit ContourFinder(Params p) : p_(p) {}

  /// `edges` CV_8UC1 (EdgeDetector::Result::kept), `depth_mm` the filled depth, `keep` the range
  /// filter mask. Returns candidates in findContours order.
  std::vector<Candidate> Find(const cv::Mat1b& edges, const cv::Mat1w& depth_mm,
                              const cv::Mat1b& keep, const CameraIntrinsics& K, const Pose& X_WC,
                              ViewKind view) const;

  /// Edge components that enclose nothing (open edges), for the debug output.
  static std::vector<std::vector<cv::Point>> OpenEdges(const cv::Mat1b& edges, int min_length_px);

  const Params& params() const { return p_; }

 private:
  // The largest outer border of the refined feature mask (its pixels offset by `offset`) into
  // cand.outline, and its holes of at least min_region_px pixels into cand.inner.
  void RefinedOutline(const cv::Mat1b& feature, cv::Point offset, Candidate& cand) const;
  Params p_;
};

}  // namespace kittwin::vision
