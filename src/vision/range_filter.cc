#include "vision/range_filter.h"

#include <cmath>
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

RangeFilter::Result RangeFilter::Apply(const cv::Mat& depth_mm, const CameraIntrinsics& K) const {
  KITTWIN_DEMAND(depth_mm.type() == CV_16UC1);
  Result r;
  const int W = depth_mm.cols, H = depth_mm.rows;
  // Range in mm per pixel (0 = no data), kept in a float image; histogram in 1 mm bins.
  cv::Mat1f range(H, W);
  constexpr int kBins = 20000;  // 20 m
  std::vector<int> hist(kBins, 0);
  const double near_mm = p_.near_cut_m * 1000.0;
  for (int v = 0; v < H; ++v) {
    const uint16_t* d = depth_mm.ptr<uint16_t>(v);
    float* rr = range.ptr<float>(v);
    const double y = (v - K.cy) / K.fy;
    for (int u = 0; u < W; ++u) {
      if (d[u] == 0) {
        rr[u] = 0;
        continue;
      }
      const double x = (u - K.cx) / K.fx;
      const double rng = d[u] * std::sqrt(1.0 + x * x + y * y);
      rr[u] = static_cast<float>(rng);
      if (rng >= near_mm) ++hist[std::min(kBins - 1, static_cast<int>(rng))];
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
  r.keep = cv::Mat1b::zeros(H, W);
  if (first_bin < 0) return r;
  r.first_range_m = first_bin / 1000.0;
  r.near_mm = near_mm;
  r.far_mm = (r.first_range_m + p_.beyond_first_m) * 1000.0;
  const float lo = static_cast<float>(r.near_mm), hi = static_cast<float>(r.far_mm);
  for (int v = 0; v < H; ++v) {
    const float* rr = range.ptr<float>(v);
    uint8_t* k = r.keep.ptr<uint8_t>(v);
    for (int u = 0; u < W; ++u) {
      if (rr[u] > 0 && rr[u] >= lo && rr[u] <= hi) {
        k[u] = 255;
        ++r.kept;
      }
    }
  }
  return r;
}

cv::Mat1b RangeFilter::InRange(const cv::Mat& depth_mm, const CameraIntrinsics& K, double near_mm,
                               double far_mm) {
  KITTWIN_DEMAND(depth_mm.type() == CV_16UC1);
  cv::Mat1b keep = cv::Mat1b::zeros(depth_mm.size());
  for (int v = 0; v < depth_mm.rows; ++v) {
    const uint16_t* d = depth_mm.ptr<uint16_t>(v);
    uint8_t* k = keep.ptr<uint8_t>(v);
    const double y = (v - K.cy) / K.fy;
    for (int u = 0; u < depth_mm.cols; ++u) {
      if (d[u] == 0) continue;
      const double x = (u - K.cx) / K.fx;
      const double rng = d[u] * std::sqrt(1.0 + x * x + y * y);
      if (rng >= near_mm && rng <= far_mm) k[u] = 255;
    }
  }
  return keep;
}

}  // namespace kittwin::vision
