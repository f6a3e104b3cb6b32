#include "vision/edge_detector.h"

#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "vision/median5.h"

namespace kittwin::vision {

EdgeDetector::Params EdgeDetector::Params::Read(const ParamSet& s) {
  Params p;
  p.canny_low_mm = s.Double("canny_low_mm", p.canny_low_mm, 0.1, 1000);
  p.canny_high_mm = s.Double("canny_high_mm", p.canny_high_mm, 0.1, 1000);
  if (p.canny_high_mm < p.canny_low_mm) {
    throw InputError(s.context() + ": key 'canny_high_mm' must be >= canny_low_mm");
  }
  p.median_px = s.Int("median_px", p.median_px, 1, 5);
  if (p.median_px % 2 == 0) throw InputError(s.context() + ": key 'median_px' must be 1, 3 or 5");
  p.fill_px = s.Int("fill_px", p.fill_px, 0, 50);
  p.clean_kernel_px = s.Int("clean_kernel_px", p.clean_kernel_px, 1, 15);
  if (p.clean_kernel_px % 2 == 0) {
    throw InputError(s.context() + ": key 'clean_kernel_px' must be odd");
  }
  p.clean_iterations = s.Int("clean_iterations", p.clean_iterations, 0, 10);
  p.keep_margin_px = s.Int("keep_margin_px", p.keep_margin_px, 0, 20);
  return p;
}

EdgeDetector::Result EdgeDetector::Apply(
    const cv::Mat& depth_mm, const cv::Mat1b& keep_raw,
    const std::function<cv::Mat1b(const cv::Mat1w&)>& keep_of_filled) const {
  Result r;
  Apply(depth_mm, keep_raw, keep_of_filled, r);
  return r;
}

void EdgeDetector::Apply(const cv::Mat& depth_mm, const cv::Mat1b& keep_raw,
                         const std::function<cv::Mat1b(const cv::Mat1w&)>& keep_of_filled,
                         Result& r) const {
  KITTWIN_DEMAND(depth_mm.type() == CV_16UC1 && keep_raw.size() == depth_mm.size());
  // Fill no-data pixels with the largest (farthest) depth within fill_px.
  // The farthest depth is taken from a 3x3 median of the frame, not from the frame itself: the
  // sensor's flying pixels at depth steps (single pixels 30-90 mm beyond the far side, often
  // next to a shadow) would otherwise be spread over the whole shadow, and the pit they make
  // draws its own edge ring that breaks the part's outline (close views, where shadows are
  // wider in pixels).
  // Intermediate images live in per-thread buffers reused frame after frame (a fresh 640x480
  // buffer per step is page-faulted afresh by glibc's mmap'd allocations).
  thread_local struct {
    cv::Mat despeckled, grown, no_data, filled_raw, d16, dx, dy, closed, keep_grown;
  } w;
  const cv::Mat* src = &depth_mm;
  if (p_.fill_px > 0) {
    depth_mm.copyTo(w.filled_raw);
    cv::medianBlur(depth_mm, w.despeckled, 3);
    cv::dilate(w.despeckled, w.grown,
               cv::getStructuringElement(cv::MORPH_RECT, {2 * p_.fill_px + 1, 2 * p_.fill_px + 1}));
    cv::compare(depth_mm, 0, w.no_data, cv::CMP_EQ);
    w.grown.copyTo(w.filled_raw, w.no_data);
    src = &w.filled_raw;
  }
  cv::Mat1w& d = r.depth_filled;
  if (p_.median_px == 5) {
    MedianBlur5(*src, d);  // = cv::medianBlur(*src, d, 5), in a fraction of its time
  } else if (p_.median_px > 1) {
    cv::medianBlur(*src, d, p_.median_px);
  } else {
    src->copyTo(d);
  }
  // Sobel in mm (16S: depths up to 32.7 m), Canny on the given derivatives. A step of h mm
  // gives a 3x3 Sobel response of 4h, hence the factor.
  d.convertTo(w.d16, CV_16S);
  cv::Sobel(w.d16, w.dx, CV_16S, 1, 0, 3);
  cv::Sobel(w.d16, w.dy, CV_16S, 0, 1, 3);
  cv::Canny(w.dx, w.dy, r.raw, 4.0 * p_.canny_low_mm, 4.0 * p_.canny_high_mm, true);
  if (p_.clean_kernel_px > 1 && p_.clean_iterations > 0) {
    const cv::Mat k =
        cv::getStructuringElement(cv::MORPH_RECT, {p_.clean_kernel_px, p_.clean_kernel_px});
    cv::dilate(r.raw, w.closed, k, {-1, -1}, p_.clean_iterations);
    cv::erode(w.closed, r.cleaned, k, {-1, -1}, p_.clean_iterations);
  } else {
    r.raw.copyTo(r.cleaned);
  }
  const cv::Mat1b keep = keep_of_filled ? keep_of_filled(r.depth_filled) : keep_raw;
  const cv::Mat* keep_grown = &keep;
  if (p_.keep_margin_px > 0) {
    cv::dilate(keep, w.keep_grown,
               cv::getStructuringElement(cv::MORPH_RECT,
                                         {2 * p_.keep_margin_px + 1, 2 * p_.keep_margin_px + 1}));
    keep_grown = &w.keep_grown;
  }
  cv::bitwise_and(r.cleaned, *keep_grown, r.kept);
}

}  // namespace kittwin::vision
