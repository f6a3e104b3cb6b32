// Stage 5: matching objects to holes by shape (paper 3.1): the Hu-moment distance of the two
// outlines (cv::matchShapes on their W-plane contours, in mm) plus the area filter (a hole must
// be somewhat larger than its part: area_ratio = hole/object in [area_ratio_min, area_ratio_max]).
// With grow_objects (default) the Hu distance compares the hole with the object's outline grown
// by expected_gap_m, the shape the pocket really has (a 2.25 mm offset rounds an L's corners and
// fills a gear's gaps, which moved the raw Hu distance of a part to its own pocket to 0.25).
//   paper:  objects in order, each takes the free feasible hole of least Hu distance (greedy).
//   global: the one-to-one assignment minimising the total cost (Hungarian), with
//           cost = hu_distance + area_weight * |ln(area_ratio / expected_ratio)|
//                  + fit_weight * fit_rms_mm,
//           where the expected ratio is that of the object's outline grown by expected_gap_m and
//           fit_rms_mm the RMS difference of the two outlines' radial signatures (farthest
//           distance from the centroid per 2-degree bin; the object's outline grown by the gap)
//           at their best relative turn, computed for the pairs the area filter keeps. Hu moments
//           of two small detailed outlines of the same area (the paper's No.2 and No.5, whose
//           mismatches were most of Table 1's) nearly tie when the contours are not sharp; the
//           fit does not.
#pragma once

#include <array>
#include <opencv2/core/types.hpp>
#include <vector>

#include "common/params.h"
#include "vision/detection.h"

namespace kittwin::vision {

enum class MatchMode { kPaper, kGlobal };
const char* ToString(MatchMode mode);
/// "paper" / "global"; InputError otherwise.
MatchMode ParseMatchMode(const std::string& text);

class Matcher {
 public:
  struct Params {
    int hu_method = 1;            // cv::ShapeMatchModes: 1 = I1, 2 = I2, 3 = I3
    double area_ratio_min = 0.9;  // hole area / object area
    double area_ratio_max = 1.8;
    double area_weight = 0.0;         // weight of the area term (0: on the rendered paper cell it
                                      // cost more matches than it saved)
    double expected_gap_m = 0.00225;  // clearance per side the box gives (cell description)
    bool grow_objects = true;         // compare the hole with the object's outline grown by the gap
    double fit_weight = 0.02;         // global: weight of the fit term, per mm of signature RMS
    /// Declared keys: hu_method, area_ratio_min, area_ratio_max, area_weight, expected_gap_m,
    /// grow_objects, fit_weight.
    static Params Read(const ParamSet& p);
  };

  Matcher() = default;
  explicit Matcher(Params p) : p_(p) {}
  MatchResult Match(const std::vector<Detection>& objects, const std::vector<Detection>& holes,
                    MatchMode mode) const;
  const Params& params() const { return p_; }

 private:
  Params p_;
};

/// Angular bins of RadialSignature (2 degrees each).
inline constexpr int kSignatureBins = 180;

/// The outline's farthest distance from the origin (its centroid) in each of kSignatureBins
/// angular bins, in the contour's units; empty for fewer than 3 points.
std::vector<double> RadialSignature(const std::vector<cv::Point2f>& contour_centred);

/// The RMS difference of two radial signatures at the best of every circular shift (the
/// outlines' fit over rotations, in the signatures' units).
double SignatureDistance(const std::vector<double>& a, const std::vector<double>& b);

/// Hu moments of a contour (cv::HuMoments(cv::moments(contour))).
std::array<double, 7> ContourHu(const std::vector<cv::Point2f>& contour);

/// cv::matchShapes(a, b, method) from the two contours' Hu moments: the same formula on the same
/// values, so the same distance, with each contour's moments computed once instead of per pair.
double HuDistance(const std::array<double, 7>& a, const std::array<double, 7>& b, int method);

}  // namespace kittwin::vision
