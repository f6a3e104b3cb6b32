#include "vision/edge_detector.h"

#include <algorithm>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "common/error.h"
#include "vision/median5.h"

namespace kittwin::vision {

__attribute__((target_clones("avx2", "default"))) void Sobel3OfDepth(const cv::Mat1w& depth,
                                                                     cv::Mat1s& dx, cv::Mat1s& dy) {
  const int W = depth.cols, H = depth.rows;
  if (W < 2 || H < 2) {  // (BORDER_REFLECT_101 needs 2 pixels; OpenCV handles the rest)
    cv::Mat d16;
    depth.convertTo(d16, CV_16S);
    cv::Sobel(d16, dx, CV_16S, 1, 0, 3);
    cv::Sobel(d16, dy, CV_16S, 0, 1, 3);
    return;
  }
  dx.create(depth.size());
  dy.create(depth.size());
  // Rows y-1, y, y+1 of min(depth, 32767) (convertTo's saturation), with the two columns
  // BORDER_REFLECT_101 puts beyond each end (x = -1 is x = 1, x = W is x = W - 2).
  thread_local std::vector<int32_t> rows;
  rows.resize(3 * static_cast<size_t>(W + 2));
  auto load = [&](int y, int32_t* r) {
    const uint16_t* d = depth.ptr<uint16_t>(y);
    for (int x = 0; x < W; ++x) r[x + 1] = std::min<int32_t>(d[x], 32767);
    r[0] = r[2];
    r[W + 1] = r[W - 1];
  };
  // Row r of the image in buf[r % 3] (each row converted once); rows -1 and H reflect to 1, H-2.
  int32_t* buf[3] = {rows.data(), rows.data() + (W + 2), rows.data() + 2 * (W + 2)};
  load(0, buf[0]);
  load(1, buf[1]);
  for (int y = 0; y < H; ++y) {
    if (y + 1 < H && y >= 1) load(y + 1, buf[(y + 1) % 3]);
    const int32_t* m = buf[y % 3];
    const int32_t* a = y == 0 ? buf[1] : buf[(y + 2) % 3];                // row y - 1
    const int32_t* b = y == H - 1 ? buf[(H - 2) % 3] : buf[(y + 1) % 3];  // row y + 1
    int16_t* ox = dx.ptr<int16_t>(y);
    int16_t* oy = dy.ptr<int16_t>(y);
    for (int x = 0; x < W; ++x) {
      // Columns x-1, x, x+1 are at x, x+1, x+2.
      const int32_t gx = (a[x + 2] + 2 * m[x + 2] + b[x + 2]) - (a[x] + 2 * m[x] + b[x]);
      const int32_t gy = (b[x] + 2 * b[x + 1] + b[x + 2]) - (a[x] + 2 * a[x + 1] + a[x + 2]);
      ox[x] = static_cast<int16_t>(std::clamp<int32_t>(gx, -32768, 32767));
      oy[x] = static_cast<int16_t>(std::clamp<int32_t>(gy, -32768, 32767));
    }
  }
}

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
    cv::Mat despeckled, grown, no_data, filled_raw, closed, keep_grown;
    cv::Mat1s dx, dy;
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
  Sobel3OfDepth(d, w.dx, w.dy);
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
