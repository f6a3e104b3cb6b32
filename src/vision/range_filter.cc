#include "vision/range_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <vector>

#include "common/error.h"

namespace kittwin::vision {

RangeFilter::Params RangeFilter::Params::Read(const ParamSet& s) {
  Params p;
  p.near_cut_m = s.Double("near_cut_m", p.near_cut_m, 0.0, 10.0);
  p.beyond_first_m = s.Double("beyond_first_m", p.beyond_first_m, 0.001, 10.0);
  p.first_object_pixels = s.Int("first_object_pixels", p.first_object_pixels, 1, 100000);
  return p;
}

namespace {

// Range per mm of depth at every pixel, sqrt(1 + x^2 + y^2) on the pixel's ray; cached per
// thread for the last intrinsics (the same camera frame after frame).
const cv::Mat1f& RangePerDepth(const CameraIntrinsics& K) {
  thread_local CameraIntrinsics cached{};
  thread_local cv::Mat1f factor;
  if (factor.empty() || cached.width != K.width || cached.height != K.height || cached.fx != K.fx ||
      cached.fy != K.fy || cached.cx != K.cx || cached.cy != K.cy) {
    factor.create(K.height, K.width);
    for (int v = 0; v < K.height; ++v) {
      const double y = (v - K.cy) / K.fy;
      float* f = factor.ptr<float>(v);
      for (int u = 0; u < K.width; ++u) {
        const double x = (u - K.cx) / K.fx;
        f[u] = static_cast<float>(std::sqrt(1.0 + x * x + y * y));
      }
    }
    cached = K;
  }
  return factor;
}

// Range in mm (0 where there is no data).
// In a per-thread buffer, valid until the next call.
const cv::Mat1f& RangeMm(const cv::Mat& depth_mm, const CameraIntrinsics& K) {
  KITTWIN_DEMAND(depth_mm.rows == K.height && depth_mm.cols == K.width);
  KITTWIN_DEMAND(depth_mm.type() == CV_16UC1);
  thread_local cv::Mat1f range;
  range.create(depth_mm.size());
  const cv::Mat1f& factor = RangePerDepth(K);
  // float(depth) * factor in one pass: what convertTo(CV_32F) then cv::multiply compute (the
  // conversion of a 16-bit integer is exact, then one float product per pixel).
  for (int v = 0; v < depth_mm.rows; ++v) {
    const uint16_t* d = depth_mm.ptr<uint16_t>(v);
    const float* f = factor.ptr<float>(v);
    float* r = range.ptr<float>(v);
    for (int u = 0; u < depth_mm.cols; ++u) r[u] = static_cast<float>(d[u]) * f[u];
  }
  return range;
}

// 255 where range lies in [near_mm, far_mm], as cv::inRange(range, near, far) computes it for a
// float image (both bounds rounded to float, inclusive; RangeFilterTest.BetweenEqualsInRange);
// returns the number of such pixels.
int Between(const cv::Mat1f& range, double near_mm, double far_mm, cv::Mat1b& keep) {
  // No data has range 0: the lower bound is at least a micrometre.
  const float lo = static_cast<float>(std::max(near_mm, 1e-3)), hi = static_cast<float>(far_mm);
  keep.create(range.size());
  const int W = range.cols;  // (a local bound: the byte stores could alias range.cols)
  for (int v = 0; v < range.rows; ++v) {
    const float* r = range.ptr<float>(v);
    uint8_t* k = keep.ptr<uint8_t>(v);
    for (int u = 0; u < W; ++u) {
      k[u] = static_cast<uint8_t>(-static_cast<int>((r[u] >= lo) & (r[u] <= hi)));
    }
  }
  const int count = cv::countNonZero(keep);
  return count;
}

}  // namespace

RangeFilter::Result RangeFilter::Apply(const cv::Mat& depth_mm, const CameraIntrinsics& K) const {
  Result r;
  Apply(depth_mm, K, r);
  return r;
}

void RangeFilter::Apply(const cv::Mat& depth_mm, const CameraIntrinsics& K, Result& r) const {
  KITTWIN_DEMAND(depth_mm.type() == CV_16UC1);
  r.first_range_m = 0;
  r.kept = 0;
  r.near_mm = r.far_mm = 0;
  const int W = depth_mm.cols, H = depth_mm.rows;
  const cv::Mat1f& range = RangeMm(depth_mm, K);
  // The first object: the 1 mm bin (range truncated to whole mm, at most kBins - 1) where the
  // count of pixels beyond the near cut, nearest first, reaches first_object_pixels, i.e. the
  // bin of the first_object_pixels-th smallest such range (truncation is monotone). Kept in a
  // max-heap of that many ranges: a pixel is looked at only when nearer than the heap's top.
  constexpr int kBins = 20000;  // 20 m
  const double near_mm = p_.near_cut_m * 1000.0;
  const float near_f = static_cast<float>(near_mm);
  const size_t n_first = static_cast<size_t>(p_.first_object_pixels);
  thread_local std::vector<float> heap;
  heap.clear();
  float top = std::numeric_limits<float>::infinity();  // the heap's largest once it is full
  auto candidate = [&](float x) { return x < top && x > 0 && x >= near_f; };
  for (int v = 0; v < H; ++v) {
    const float* rr = range.ptr<float>(v);
    for (int u = 0; u < W; ++u) {
      if (u % 16 == 0 && u + 16 <= W) {  // skip a block of 16 without a candidate (vectorised)
        int any = 0;
        for (int j = 0; j < 16; ++j) any |= candidate(rr[u + j]);
        if (!any) {
          u += 15;
          continue;
        }
      }
      const float x = rr[u];
      if (!candidate(x)) continue;
      if (heap.size() == n_first) {
        std::pop_heap(heap.begin(), heap.end());
        heap.back() = x;
      } else {
        heap.push_back(x);
      }
      std::push_heap(heap.begin(), heap.end());
      if (heap.size() == n_first) top = heap.front();
    }
  }
  const int first_bin =
      heap.size() == n_first ? std::min(kBins - 1, static_cast<int>(heap.front())) : -1;
  if (first_bin < 0) {
    r.keep.create(H, W);
    r.keep.setTo(0);
    return;
  }
  r.first_range_m = first_bin / 1000.0;
  r.near_mm = near_mm;
  r.far_mm = (r.first_range_m + p_.beyond_first_m) * 1000.0;
  r.kept = Between(range, r.near_mm, r.far_mm, r.keep);
}

cv::Mat1b RangeFilter::InRange(const cv::Mat& depth_mm, const CameraIntrinsics& K, double near_mm,
                               double far_mm) {
  cv::Mat1b keep;
  InRange(depth_mm, K, near_mm, far_mm, keep);
  return keep;
}

void RangeFilter::InRange(const cv::Mat& depth_mm, const CameraIntrinsics& K, double near_mm,
                          double far_mm, cv::Mat1b& keep) {
  KITTWIN_DEMAND(depth_mm.type() == CV_16UC1);
  Between(RangeMm(depth_mm, K), near_mm, far_mm, keep);
}

}  // namespace kittwin::vision
