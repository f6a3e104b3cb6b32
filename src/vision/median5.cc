#include "vision/median5.h"

#include <immintrin.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace kittwin::vision {
namespace {

#define KITTWIN_M5_NAME Rows512
#define KITTWIN_M5_TARGET "avx512f,avx512bw"
#define KITTWIN_M5_VEC __m512i
#define KITTWIN_M5_LANES 32
#define KITTWIN_M5_LOAD(p) _mm512_loadu_si512(static_cast<const void*>(p))
#define KITTWIN_M5_STORE(p, v) _mm512_storeu_si512(static_cast<void*>(p), v)
#define MN _mm512_min_epu16
#define MX _mm512_max_epu16
#include "vision/median5_rows.inc"

#define KITTWIN_M5_NAME Rows256
#define KITTWIN_M5_TARGET "avx2"
#define KITTWIN_M5_VEC __m256i
#define KITTWIN_M5_LANES 16
#define KITTWIN_M5_LOAD(p) _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p))
#define KITTWIN_M5_STORE(p, v) _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), v)
#define MN _mm256_min_epu16
#define MX _mm256_max_epu16
#include "vision/median5_rows.inc"

using RowsFn = void (*)(const cv::Mat1w&, cv::Mat1w&, int, int, uint16_t*);

RowsFn Kernel() {
  static const RowsFn fn = []() -> RowsFn {
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512f")) return Rows512;
    if (__builtin_cpu_supports("avx2")) return Rows256;
    return nullptr;
  }();
  return fn;
}

}  // namespace

void MedianBlur5(const cv::Mat1w& src, cv::Mat1w& dst) {
  const RowsFn rows = Kernel();
  if (!rows || src.empty()) {
    cv::medianBlur(src, dst, 5);
    return;
  }
  CV_Assert(src.data != dst.data || src.empty());
  dst.create(src.size());
  const int W = src.cols, H = src.rows;
  // Stripes of rows over OpenCV's threads; each stripe has its own rank rows.
  const int stripes = std::max(1, std::min(H / 16, 2 * std::max(1, cv::getNumThreads())));
  const size_t scratch = 5 * static_cast<size_t>(W + 4 + 2 * 32);
  cv::parallel_for_(cv::Range(0, stripes), [&](const cv::Range& r) {
    thread_local std::vector<uint16_t> sorted;
    if (sorted.size() < scratch) sorted.resize(scratch);
    for (int s = r.start; s < r.end; ++s) {
      rows(src, dst, H * s / stripes, H * (s + 1) / stripes, sorted.data());
    }
  });
}

}  // namespace kittwin::vision
