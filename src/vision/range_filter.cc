#include "vision/range_filter.h"

#include <algorithm>
#include <cmath>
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
  thread_local cv::Mat1f range;
  depth_mm.convertTo(range, CV_32F);
  cv::multiply(range, RangePerDepth(K), range);
  return range;
}

void Between(const cv::Mat1f& range, double near_mm, double far_mm, cv::Mat1b& keep) {
  // No data has range 0: the lower bound is at least a micrometre.
  cv::inRange(range, std::max(near_mm, 1e-3), far_mm, keep);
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
  // Histogram of ranges beyond the near cut in 1 mm bins (a per-thread buffer).
  constexpr int kBins = 20000;  // 20 m
  thread_local std::vector<int> hist;
  hist.assign(kBins, 0);
  const double near_mm = p_.near_cut_m * 1000.0;
  const float near_f = static_cast<float>(near_mm);
  for (int v = 0; v < H; ++v) {
    const float* rr = range.ptr<float>(v);
    for (int u = 0; u < W; ++u) {
      if (rr[u] > 0 && rr[u] >= near_f) ++hist[std::min(kBins - 1, static_cast<int>(rr[u]))];
    }
  }
  int acc = 0, first_bin = -1;
  for (int i = 0; i < kBins; ++i) {
    acc += hist[i];
    if (acc >= p_.first_object_pixels) {
      first_bin = i;
      break;
    }
  }
  if (first_bin < 0) {
    r.keep.create(H, W);
    r.keep.setTo(0);
    return;
  }
  r.first_range_m = first_bin / 1000.0;
  r.near_mm = near_mm;
  r.far_mm = (r.first_range_m + p_.beyond_first_m) * 1000.0;
  Between(range, r.near_mm, r.far_mm, r.keep);
  r.kept = cv::countNonZero(r.keep);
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
