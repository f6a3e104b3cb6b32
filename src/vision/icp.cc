#include "vision/icp.h"

#include <immintrin.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "vision/pca.h"

namespace kittwin::vision {
namespace {

double WrapPi(double a) {
  a = std::fmod(a + M_PI, 2 * M_PI);
  if (a < 0) a += 2 * M_PI;
  return a - M_PI;
}

Eigen::Vector2d Mean(const std::vector<Eigen::Vector2d>& pts) {
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (const auto& p : pts) m += p;
  return pts.empty() ? m : Eigen::Vector2d(m / static_cast<double>(pts.size()));
}

// A rows x cols image of `type` in per-thread storage `slot` that only grows: grids of every
// size reuse one allocation (a fresh grid of a few hundred kB is page-faulted afresh per call).
// Valid until the next call with the same slot in this thread.
cv::Mat ScratchImage(int slot, int rows, int cols, int type) {
  thread_local std::vector<cv::Mat> storage;
  if (static_cast<int>(storage.size()) <= slot) storage.resize(slot + 1);
  const size_t bytes = static_cast<size_t>(rows) * cols * CV_ELEM_SIZE(type);
  cv::Mat& s = storage[slot];
  // Each slot starts at its own offset in a page (slots at equal page offsets that one loop
  // reads and writes in step, as the distance transform's, would share cache sets).
  const size_t skew = 320 * static_cast<size_t>(slot % 12);
  if (s.total() < bytes + skew) s.create(1, static_cast<int>(bytes + bytes / 4 + skew + 64), CV_8U);
  return cv::Mat(rows, cols, type, s.data + skew);
}
enum Slot { kGridSrc, kGridDist, kGridLabels, kGrowInside, kGrowGrown, kGrowAlongX };

// _mm256_i32gather_pd with a defined source (the plain one trips -Wmaybe-uninitialized).
__attribute__((target("avx2"))) inline __m256d Gather(const double* base, __m128i index) {
  return _mm256_mask_i32gather_pd(_mm256_setzero_pd(), base, index,
                                  _mm256_castsi256_pd(_mm256_set1_epi64x(-1)), 8);
}

// Nearest target point by lookup: a distance transform with labels over a fine grid gives the
// nearest target sample of every cell (stored per cell), then the exact nearest point is found
// on the outline's six segments around that sample (target = a closed resampled outline).
class NearestGrid {
 public:
  NearestGrid(const std::vector<Eigen::Vector2d>& target, double cell) : inv_cell_(1.0 / cell) {
    Eigen::Vector2d lo = target[0], hi = target[0];
    for (const auto& p : target) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double margin = 0.015;  // m around the target's box; farther points clamp to the edge
    origin_ = lo - Eigen::Vector2d::Constant(margin);
    cols_ = static_cast<int>((hi.x() - lo.x() + 2 * margin) / cell) + 1;
    rows_ = static_cast<int>((hi.y() - lo.y() + 2 * margin) / cell) + 1;
    // Grids and per-cell tables in per-thread storage (one NearestGrid at a time per thread).
    cv::Mat1b src = ScratchImage(kGridSrc, rows_, cols_, CV_8U);
    src.setTo(255);
    thread_local std::vector<int> pixel_index, index;
    pixel_index.assign(static_cast<size_t>(rows_) * cols_, -1);
    for (size_t i = 0; i < target.size(); ++i) {
      const int c = Cell(target[i]);
      src(c / cols_, c % cols_) = 0;
      pixel_index[c] = static_cast<int>(i);
    }
    cv::Mat dist = ScratchImage(kGridDist, rows_, cols_, CV_32F),
            labels = ScratchImage(kGridLabels, rows_, cols_, CV_32S);
    cv::distanceTransform(src, dist, labels, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
    // Label -> target index: labels number the zero pixels in scan order.
    std::vector<int> label_to_index(static_cast<size_t>(target.size()) + 2, 0);
    for (int y = 0; y < rows_; ++y) {
      for (int x = 0; x < cols_; ++x) {
        if (src(y, x) == 0) {
          const int label = labels.at<int>(y, x);
          if (label >= 0 && label < static_cast<int>(label_to_index.size())) {
            label_to_index[label] = pixel_index[static_cast<size_t>(y) * cols_ + x];
          }
        }
      }
    }
    index.resize(static_cast<size_t>(rows_) * cols_);
    index_ = index.data();
    for (int y = 0; y < rows_; ++y) {
      const int* l = labels.ptr<int>(y);
      for (int x = 0; x < cols_; ++x) {
        const int label = l[x];
        index[static_cast<size_t>(y) * cols_ + x] =
            (label >= 0 && label < static_cast<int>(label_to_index.size()))
                ? std::max(0, label_to_index[label])
                : 0;
      }
    }
    // Segments idx-3 .. idx+2 around sample idx are segs_[idx .. idx+5].
    const int n = static_cast<int>(target.size());
    segs_.resize(n + 6);
    for (int j = 0; j < n + 6; ++j) {
      const Eigen::Vector2d& a = target[((j - 3) % n + n) % n];
      const Eigen::Vector2d& b = target[((j - 2) % n + n) % n];
      const Eigen::Vector2d e = b - a;
      const double len2 = e.squaredNorm();
      segs_[j] = {a, e, len2 > 0 ? 1.0 / len2 : 0.0};
    }
    samples_ = target;
  }
  // `normal` (if given): the unit direction from the nearest point to p, or the nearest
  // segment's normal when p lies on the outline.
  Eigen::Vector2d Nearest(const Eigen::Vector2d& p, Eigen::Vector2d* normal = nullptr) const {
    int idx, best_k;
    const Eigen::Vector2d best = NearestOf(p, idx, best_k);
    if (normal) *normal = NormalAt(p, best, idx, best_k);
    return best;
  }
  // Nearest(p[i]) for n points into best[i] (and the normals if `normal`): 4 points at a time
  // with AVX2 when the CPU has it, lane by lane the same operations in the same order as
  // NearestOf (no fused multiply-add), so the same points; the rest one by one.
  void NearestMany(const Eigen::Vector2d* p, int n, Eigen::Vector2d* best,
                   Eigen::Vector2d* normal = nullptr) const {
    static const bool avx2 = [] {
      __builtin_cpu_init();
      return __builtin_cpu_supports("avx2") != 0;
    }();
    int i = avx2 ? NearestMany4(p, n, best, normal) : 0;
    for (; i < n; ++i) best[i] = Nearest(p[i], normal ? normal + i : nullptr);
  }

 private:
  Eigen::Vector2d NearestOf(const Eigen::Vector2d& p, int& idx, int& best_k) const {
    idx = index_[Cell(p)];
    Eigen::Vector2d best = samples_[idx];
    double bd = (best - p).squaredNorm();
    best_k = 3;  // the segment starting at the sample
    for (int k = 0; k < 6; ++k) {
      const Seg& s = segs_[idx + k];
      const double t = std::clamp((p - s.a).dot(s.e) * s.inv_len2, 0.0, 1.0);
      const Eigen::Vector2d q = s.a + t * s.e;
      const double d = (q - p).squaredNorm();
      if (d < bd) {
        bd = d;
        best = q;
        best_k = k;
      }
    }
    return best;
  }
  // bd of NearestOf is (q - p).squaredNorm() of its winner q = best: recomputed alike.
  Eigen::Vector2d NormalAt(const Eigen::Vector2d& p, const Eigen::Vector2d& best, int idx,
                           int best_k) const {
    const double bd = (best - p).squaredNorm();
    if (bd > 1e-18) return (p - best) / std::sqrt(bd);
    const Eigen::Vector2d& e = segs_[idx + best_k].e;
    return Eigen::Vector2d(-e.y(), e.x()).normalized();
  }
  // NearestOf of points 0 .. 4k-1 (the largest multiple of 4 up to n) by AVX2; returns 4k.
  __attribute__((target("avx2"))) int NearestMany4(const Eigen::Vector2d* p, int n,
                                                   Eigen::Vector2d* best,
                                                   Eigen::Vector2d* normal) const {
    static_assert(sizeof(Seg) % sizeof(double) == 0 && sizeof(Eigen::Vector2d) == 16);
    constexpr int kSeg = sizeof(Seg) / sizeof(double);  // Seg = a.x a.y e.x e.y inv_len2 (pad)
    const double* segs = reinterpret_cast<const double*>(segs_.data());
    const double* samples = reinterpret_cast<const double*>(samples_.data());
    const __m256d ox = _mm256_set1_pd(origin_.x()), oy = _mm256_set1_pd(origin_.y());
    const __m256d inv = _mm256_set1_pd(inv_cell_), half = _mm256_set1_pd(0.5);
    const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
    const __m128i cmax = _mm_set1_epi32(cols_ - 1), rmax = _mm_set1_epi32(rows_ - 1);
    const __m128i izero = _mm_setzero_si128(), cols = _mm_set1_epi32(cols_);
    const int n4 = n / 4 * 4;
    for (int i = 0; i < n4; i += 4) {
      const __m256d x = _mm256_set_pd(p[i + 3].x(), p[i + 2].x(), p[i + 1].x(), p[i].x());
      const __m256d y = _mm256_set_pd(p[i + 3].y(), p[i + 2].y(), p[i + 1].y(), p[i].y());
      // Cell: clamp(int((x - o) * inv + 0.5)) (truncation, as static_cast<int>).
      __m128i cx =
          _mm256_cvttpd_epi32(_mm256_add_pd(_mm256_mul_pd(_mm256_sub_pd(x, ox), inv), half));
      __m128i cy =
          _mm256_cvttpd_epi32(_mm256_add_pd(_mm256_mul_pd(_mm256_sub_pd(y, oy), inv), half));
      cx = _mm_max_epi32(_mm_min_epi32(cx, cmax), izero);
      cy = _mm_max_epi32(_mm_min_epi32(cy, rmax), izero);
      const __m128i cell = _mm_add_epi32(_mm_mullo_epi32(cy, cols), cx);
      const __m128i idx = _mm_i32gather_epi32(index_, cell, 4);
      const __m128i idx2 = _mm_add_epi32(idx, idx);
      __m256d bx = Gather(samples, idx2);
      __m256d by = Gather(samples + 1, idx2);
      __m256d dx = _mm256_sub_pd(bx, x), dy = _mm256_sub_pd(by, y);
      __m256d bd = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
      __m256d bk = _mm256_set1_pd(3.0);
      const __m128i base = _mm_mullo_epi32(idx, _mm_set1_epi32(kSeg));
      for (int k = 0; k < 6; ++k) {
        const __m128i o = _mm_add_epi32(base, _mm_set1_epi32(k * kSeg));
        const __m256d ax = Gather(segs, o);
        const __m256d ay = Gather(segs + 1, o);
        const __m256d ex = Gather(segs + 2, o);
        const __m256d ey = Gather(segs + 3, o);
        const __m256d il = Gather(segs + 4, o);
        // t = clamp(((x - ax) ex + (y - ay) ey) il, 0, 1): max(0, t) keeps t unless 0 > t,
        // min(1, t) keeps t unless 1 < t, as std::clamp.
        __m256d t = _mm256_add_pd(_mm256_mul_pd(_mm256_sub_pd(x, ax), ex),
                                  _mm256_mul_pd(_mm256_sub_pd(y, ay), ey));
        t = _mm256_min_pd(one, _mm256_max_pd(zero, _mm256_mul_pd(t, il)));
        const __m256d qx = _mm256_add_pd(ax, _mm256_mul_pd(t, ex));
        const __m256d qy = _mm256_add_pd(ay, _mm256_mul_pd(t, ey));
        const __m256d ddx = _mm256_sub_pd(qx, x), ddy = _mm256_sub_pd(qy, y);
        const __m256d d = _mm256_add_pd(_mm256_mul_pd(ddx, ddx), _mm256_mul_pd(ddy, ddy));
        const __m256d lt = _mm256_cmp_pd(d, bd, _CMP_LT_OQ);
        bd = _mm256_blendv_pd(bd, d, lt);
        bx = _mm256_blendv_pd(bx, qx, lt);
        by = _mm256_blendv_pd(by, qy, lt);
        bk = _mm256_blendv_pd(bk, _mm256_set1_pd(k), lt);
      }
      alignas(32) double rx[4], ry[4], rk[4];
      alignas(16) int ri[4];
      _mm256_store_pd(rx, bx);
      _mm256_store_pd(ry, by);
      _mm256_store_pd(rk, bk);
      _mm_store_si128(reinterpret_cast<__m128i*>(ri), idx);
      for (int j = 0; j < 4; ++j) {
        best[i + j] = Eigen::Vector2d(rx[j], ry[j]);
        if (normal) normal[i + j] = NormalAt(p[i + j], best[i + j], ri[j], static_cast<int>(rk[j]));
      }
    }
    return n4;
  }

  struct Seg {
    Eigen::Vector2d a, e;
    double inv_len2;
  };
  // Row-major cell of a point, clamped to the grid (x + 0.5 truncated: round to nearest for the
  // non-negative coordinates; negative ones clamp to 0 either way).
  int Cell(const Eigen::Vector2d& p) const {
    const int x =
        std::clamp(static_cast<int>((p.x() - origin_.x()) * inv_cell_ + 0.5), 0, cols_ - 1);
    const int y =
        std::clamp(static_cast<int>((p.y() - origin_.y()) * inv_cell_ + 0.5), 0, rows_ - 1);
    return y * cols_ + x;
  }
  double inv_cell_;
  Eigen::Vector2d origin_;
  int cols_ = 0, rows_ = 0;
  const int* index_ = nullptr;  // per cell: the nearest target sample (per-thread storage)
  std::vector<Seg> segs_;
  std::vector<Eigen::Vector2d> samples_;
};

// Nearest points on a few closed loops (the inner outlines: a through-hole, a pin) by trying
// every segment: they are short (tens of samples each), unlike the outer outline with its grid.
class NearestLoops {
 public:
  NearestLoops() = default;
  explicit NearestLoops(const std::vector<std::vector<Eigen::Vector2d>>& loops) {
    for (const auto& l : loops) {
      for (size_t i = 0; i < l.size(); ++i) {
        const Eigen::Vector2d e = l[(i + 1) % l.size()] - l[i];
        const double len2 = e.squaredNorm();
        segs_.push_back({l[i], e, len2 > 0 ? 1.0 / len2 : 0.0});
      }
    }
  }
  bool empty() const { return segs_.empty(); }
  // `normal` (if given): the unit direction from the nearest point to p, or the segment's
  // normal when p lies on it.
  Eigen::Vector2d Nearest(const Eigen::Vector2d& p, Eigen::Vector2d* normal = nullptr) const {
    Eigen::Vector2d best = segs_[0].a;
    double bd = std::numeric_limits<double>::infinity();
    size_t best_k = 0;
    for (size_t k = 0; k < segs_.size(); ++k) {
      const Seg& s = segs_[k];
      const double t = std::clamp((p - s.a).dot(s.e) * s.inv_len2, 0.0, 1.0);
      const Eigen::Vector2d q = s.a + t * s.e;
      const double d = (q - p).squaredNorm();
      if (d < bd) {
        bd = d;
        best = q;
        best_k = k;
      }
    }
    if (normal) {
      const Eigen::Vector2d& e = segs_[best_k].e;
      *normal = bd > 1e-18 ? Eigen::Vector2d((p - best) / std::sqrt(bd))
                           : Eigen::Vector2d(Eigen::Vector2d(-e.y(), e.x()).normalized());
    }
    return best;
  }

 private:
  struct Seg {
    Eigen::Vector2d a, e;
    double inv_len2;
  };
  std::vector<Seg> segs_;
};

// The inner outlines' part of the fit: the object's inner samples (centred as its outer cloud)
// against the hole's inner loops. Empty (src empty) when either side has none.
struct InnerFit {
  std::vector<Eigen::Vector2d> src;
  NearestLoops target;
  std::vector<Eigen::Vector2d> target_points;  // the loops' samples (for the pictures)
  bool empty() const { return src.empty() || target.empty(); }
};

// The InnerFit of the object's loops (each shrunk by `shrink`, as its region is grown) and the
// hole's, resampled every `step` and centred on cs and ct (the outer clouds' centroids).
InnerFit MakeInnerFit(const std::vector<std::vector<Eigen::Vector2d>>& object_inner,
                      const std::vector<std::vector<Eigen::Vector2d>>& hole_inner, double shrink,
                      double step, const Eigen::Vector2d& cs, const Eigen::Vector2d& ct) {
  InnerFit f;
  for (const auto& loop : object_inner) {
    if (loop.size() < 3) continue;
    const std::vector<Eigen::Vector2d> r = ResampleClosed(ShrinkOutline(loop, shrink), step);
    if (r.size() < 3) continue;
    for (const auto& p : r) f.src.push_back(p - cs);
  }
  std::vector<std::vector<Eigen::Vector2d>> loops;
  for (const auto& loop : hole_inner) {
    if (loop.size() < 3) continue;
    std::vector<Eigen::Vector2d> r = ResampleClosed(loop, step);
    if (r.size() < 3) continue;
    for (auto& p : r) {
      p -= ct;
      f.target_points.push_back(p);
    }
    loops.push_back(std::move(r));
  }
  f.target = NearestLoops(loops);
  if (f.empty()) f = InnerFit{};
  return f;
}

Eigen::Matrix2d Rot(double a) {
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return R;
}

// RMS nearest-point distance of the moved source: the outer samples to the grid's outline and,
// with `inner` (not empty), the inner samples to the hole's inner loops, all points alike.
double Rms(const std::vector<Eigen::Vector2d>& src, const NearestGrid& g, const Eigen::Matrix2d& R,
           const Eigen::Vector2d& t, const InnerFit* inner = nullptr) {
  thread_local std::vector<Eigen::Vector2d> moved, near;
  moved.resize(src.size());
  near.resize(src.size());
  for (size_t i = 0; i < src.size(); ++i) moved[i] = R * src[i] + t;
  g.NearestMany(moved.data(), static_cast<int>(src.size()), near.data());
  double s = 0;
  for (size_t i = 0; i < src.size(); ++i) s += (moved[i] - near[i]).squaredNorm();
  size_t n = src.size();
  if (inner && !inner->empty()) {
    for (const Eigen::Vector2d& p : inner->src) {
      const Eigen::Vector2d m = R * p + t;
      s += (m - inner->target.Nearest(m)).squaredNorm();
    }
    n += inner->src.size();
  }
  return std::sqrt(s / static_cast<double>(n));
}

struct Run {
  double angle = 0, rms = std::numeric_limits<double>::infinity();
  Eigen::Vector2d t = Eigen::Vector2d::Zero();
  int iterations = 0;
};

// Point-to-point ICP from angle0 (translation t0) until an iteration turns less than tol or
// max_iterations; `moved` and `near` are scratch buffers of src's size.
Run RunIcp(const std::vector<Eigen::Vector2d>& src, const NearestGrid& g, double angle0,
           const Eigen::Vector2d& t0, int max_iterations, double tol,
           std::vector<Eigen::Vector2d>& moved, std::vector<Eigen::Vector2d>& near) {
  Run r;
  r.angle = angle0;
  r.t = t0;
  moved.resize(src.size());
  near.resize(src.size());
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::Matrix2d R = Rot(r.angle);
    // Correspondences, then the 2D Kabsch step on the centred pairs.
    Eigen::Vector2d ms = Eigen::Vector2d::Zero(), mt = Eigen::Vector2d::Zero();
    for (size_t i = 0; i < src.size(); ++i) {
      moved[i] = R * src[i] + r.t;
      ms += moved[i];
    }
    g.NearestMany(moved.data(), static_cast<int>(src.size()), near.data());
    for (size_t i = 0; i < src.size(); ++i) mt += near[i];
    ms /= static_cast<double>(src.size());
    mt /= static_cast<double>(src.size());
    Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
    for (size_t i = 0; i < src.size(); ++i) H += (moved[i] - ms) * (near[i] - mt).transpose();
    // 2D Kabsch in closed form: the rotation maximising sum q^T R p = tr(R H) turns by
    // atan2(H01 - H10, H00 + H11) (what the SVD solution gives, without its cost).
    const double da = std::atan2(H(0, 1) - H(1, 0), H(0, 0) + H(1, 1));
    const Eigen::Matrix2d dR = Rot(da);
    r.angle = WrapPi(r.angle + da);
    r.t = dR * (r.t - ms) + mt;  // x' = dR (x - ms) + mt with x = R p + t
    r.iterations = it + 1;
    if (std::abs(da) < tol && (dR * ms - ms).norm() < 1e-9) break;
  }
  r.rms = Rms(src, g, Rot(r.angle), r.t);
  return r;
}

// Gauss-Newton on the same error (squared distance of every source point to the target
// outline, linearised along the normal at its nearest point: point-to-line ICP). It has the same
// fixed points as RunIcp, reached in a few iterations instead of a slow tangential creep; the
// robust mode's starts lie near their minimum already (sweep minima, PCA). Stops when an
// iteration turns less than tol and moves less than tol_m (10 micrometres by default).
// `inner` (not empty): its points' rows join the outer ones'.
Run RunPointToLine(const std::vector<Eigen::Vector2d>& src, const NearestGrid& g, double angle0,
                   const Eigen::Vector2d& t0, int max_iterations, double tol, double tol_m,
                   std::vector<Eigen::Vector2d>& moved, const InnerFit* inner = nullptr) {
  Run r;
  r.angle = angle0;
  r.t = t0;
  moved.resize(src.size());
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::Matrix2d R = Rot(r.angle);
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (size_t i = 0; i < src.size(); ++i) {
      moved[i] = R * src[i] + r.t;
      c += moved[i];
    }
    c /= static_cast<double>(src.size());
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    thread_local std::vector<Eigen::Vector2d> near, normal;
    near.resize(src.size());
    normal.resize(src.size());
    g.NearestMany(moved.data(), static_cast<int>(src.size()), near.data(), normal.data());
    for (size_t i = 0; i < src.size(); ++i) {
      const Eigen::Vector2d& n = normal[i];
      const Eigen::Vector2d& q = near[i];
      const Eigen::Vector2d d = moved[i] - c;
      const Eigen::Vector3d a(n.y() * d.x() - n.x() * d.y(), n.x(), n.y());  // n . (J d), n
      const double res = n.dot(moved[i] - q);
      A += a * a.transpose();
      b += a * res;
    }
    if (inner && !inner->empty()) {
      for (const Eigen::Vector2d& p : inner->src) {
        const Eigen::Vector2d m = R * p + r.t;
        Eigen::Vector2d n;
        const Eigen::Vector2d q = inner->target.Nearest(m, &n);
        const Eigen::Vector2d d = m - c;
        const Eigen::Vector3d a(n.y() * d.x() - n.x() * d.y(), n.x(), n.y());
        A += a * a.transpose();
        b += a * n.dot(m - q);
      }
    }
    // A little damping keeps a flat direction (a round outline's rotation) from blowing up.
    A.diagonal().array() += 1e-9 * (A.trace() + 1e-12);
    const Eigen::Vector3d x = A.ldlt().solve(-b);
    const double da = std::clamp(x(0), -0.2, 0.2);
    const Eigen::Vector2d dt = x.tail<2>();
    const Eigen::Matrix2d dR = Rot(da);
    r.angle = WrapPi(r.angle + da);
    r.t = dR * (r.t - c) + c + dt;
    r.iterations = it + 1;
    if (std::abs(da) < tol && dt.norm() < tol_m) break;
  }
  r.rms = Rms(src, g, Rot(r.angle), r.t, inner);
  return r;
}

// The angles ICP starts from: paper, 0 alone; robust, the sweep's best `robust_starts` local
// minima, the PCA axes' difference both ways, and 0.
std::vector<double> Starts(IcpMode mode, const std::vector<double>& sweep, int robust_starts,
                           const std::vector<Eigen::Vector2d>& object_W,
                           const std::vector<Eigen::Vector2d>& hole_W) {
  std::vector<double> starts;
  if (mode == IcpMode::kPaper) {
    starts.push_back(0.0);
  } else {
    // Local minima of the sweep, best first.
    std::vector<int> minima;
    const int n = static_cast<int>(sweep.size());
    for (int k = 0; k < n; ++k) {
      if (sweep[k] <= sweep[(k + n - 1) % n] && sweep[k] <= sweep[(k + 1) % n]) minima.push_back(k);
    }
    std::sort(minima.begin(), minima.end(), [&](int a, int b) { return sweep[a] < sweep[b]; });
    for (int i = 0; i < std::min<int>(robust_starts, minima.size()); ++i) {
      starts.push_back(WrapPi(2 * M_PI * minima[i] / n));
    }
    // PCA: the difference of principal axes, both ways.
    const Pca pca;
    const Axis ao = pca.Compute(object_W), ah = pca.Compute(hole_W);
    if (ao.has_axis && ah.has_axis) {
      starts.push_back(WrapPi(ah.angle_rad - ao.angle_rad));
      starts.push_back(WrapPi(ah.angle_rad - ao.angle_rad + M_PI));
    }
    starts.push_back(0.0);
  }
  return starts;
}

}  // namespace

const char* ToString(IcpMode mode) { return mode == IcpMode::kPaper ? "paper" : "robust"; }

IcpMode ParseIcpMode(const std::string& text) {
  if (text == "paper") return IcpMode::kPaper;
  if (text == "robust") return IcpMode::kRobust;
  throw InputError("ICP mode '" + text + "' is not one of: paper, robust");
}

Icp::Params Icp::Params::Read(const ParamSet& s) {
  Params p;
  p.max_iterations = s.Int("icp_max_iterations", p.max_iterations, 1, 10000);
  p.tolerance_rad = s.Double("icp_tolerance_rad", p.tolerance_rad, 0.0, 1.0);
  p.line_tolerance_rad = s.Double("icp_line_tolerance_rad", p.line_tolerance_rad, 0.0, 1.0);
  p.line_tolerance_m = s.Double("icp_line_tolerance_m", p.line_tolerance_m, 0.0, 0.01);
  p.sample_step_m = s.Double("icp_sample_step_m", p.sample_step_m, 1e-5, 0.1);
  p.sweep_steps = s.Int("icp_sweep_steps", p.sweep_steps, 4, 3600);
  p.robust_starts = s.Int("icp_robust_starts", p.robust_starts, 1, 100);
  p.symmetric_tol_m = s.Double("icp_symmetric_tol_m", p.symmetric_tol_m, 0.0, 0.1);
  p.grow_m = s.Double("icp_grow_m", p.grow_m, 0.0, 0.05);

  return p;
}

std::vector<Eigen::Vector2d> GrowOutline(const std::vector<Eigen::Vector2d>& poly, double delta,
                                         double cell) {
  if (poly.size() < 3 || delta <= 0) return poly;
  Eigen::Vector2d lo = poly[0], hi = poly[0];
  for (const auto& p : poly) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double margin = delta + 4 * cell;
  const Eigen::Vector2d origin = lo - Eigen::Vector2d::Constant(margin);
  const int cols = static_cast<int>((hi.x() - lo.x() + 2 * margin) / cell) + 2;
  const int rows = static_cast<int>((hi.y() - lo.y() + 2 * margin) / cell) + 2;
  if (static_cast<double>(cols) * rows > 4e6) return poly;  // absurd sizes: leave as is
  std::vector<cv::Point> px;
  px.reserve(poly.size());
  for (const auto& p : poly) {
    px.emplace_back(cvRound((p.x() - origin.x()) / cell), cvRound((p.y() - origin.y()) / cell));
  }
  cv::Mat1b inside = ScratchImage(kGrowInside, rows, cols, CV_8U);
  inside.setTo(0);
  cv::fillPoly(inside, std::vector<std::vector<cv::Point>>{px}, cv::Scalar(255));
  // Cells within delta of the polygon's cells: a dilation by the disc of that radius (the same
  // set as thresholding the exact distance transform, at a fraction of its cost). The disc is
  // taken row by row: its row i spans |j| <= w_i, so the dilation is the OR over i of the image
  // dilated along x by w_i and shifted by i rows (zero outside, as BORDER_CONSTANT 0): the same
  // set as cv::dilate with the disc kernel (golden-checked), in a few byte-wise ORs per row.
  const double r = delta / cell;
  const int R = static_cast<int>(std::floor(r));
  std::vector<int> half(2 * R + 1, -1);  // w_i of row i + R (-1: empty row)
  for (int i = -R; i <= R; ++i)
    for (int j = 0; j <= R; ++j)
      if (i * i + j * j <= r * r) half[i + R] = j;
  // along_x[w] = the image dilated along x by w: along_x[w] = along_x[w-1] and its neighbours.
  std::vector<cv::Mat1b> along_x(R + 1);
  along_x[0] = inside;
  for (int w = 1; w <= R; ++w) {
    along_x[w] = ScratchImage(kGrowAlongX + w, rows, cols, CV_8U);
    for (int y = 0; y < rows; ++y) {
      const uint8_t* a = along_x[w - 1].ptr<uint8_t>(y);
      uint8_t* b = along_x[w].ptr<uint8_t>(y);
      b[0] = a[0] | (cols > 1 ? a[1] : 0);
      for (int x = 1; x + 1 < cols; ++x) b[x] = a[x - 1] | a[x] | a[x + 1];
      if (cols > 1) b[cols - 1] = a[cols - 2] | a[cols - 1];
    }
  }
  // grown(y) = OR over the disc's rows i of along_x[w_i](y + i) (rows outside count as 0).
  cv::Mat1b grown = ScratchImage(kGrowGrown, rows, cols, CV_8U);
  for (int y = 0; y < rows; ++y) {
    uint8_t* g = grown.ptr<uint8_t>(y);
    std::memset(g, 0, cols);
    for (int i = -R; i <= R; ++i) {
      const int w = half[i + R];
      if (w < 0 || y + i < 0 || y + i >= rows) continue;
      const uint8_t* h = along_x[w].ptr<uint8_t>(y + i);
      for (int x = 0; x < cols; ++x) g[x] |= h[x];
    }
  }
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(grown, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  size_t best = 0;
  for (size_t i = 1; i < contours.size(); ++i)
    if (contours[i].size() > contours[best].size()) best = i;
  if (contours.empty()) return poly;
  std::vector<Eigen::Vector2d> out;
  out.reserve(contours[best].size());
  // The traced pixels' centres lie half a cell inside the grown region's border.
  for (const auto& c : contours[best]) {
    out.emplace_back(origin.x() + c.x * cell, origin.y() + c.y * cell);
  }
  return out;
}

std::vector<Eigen::Vector2d> ShrinkOutline(const std::vector<Eigen::Vector2d>& poly, double delta,
                                           double cell) {
  if (poly.size() < 3 || delta <= 0) return poly;
  Eigen::Vector2d lo = poly[0], hi = poly[0];
  for (const auto& p : poly) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double margin = 4 * cell;
  const Eigen::Vector2d origin = lo - Eigen::Vector2d::Constant(margin);
  const int cols = static_cast<int>((hi.x() - lo.x() + 2 * margin) / cell) + 2;
  const int rows = static_cast<int>((hi.y() - lo.y() + 2 * margin) / cell) + 2;
  if (static_cast<double>(cols) * rows > 4e6) return poly;  // absurd sizes: leave as is
  std::vector<cv::Point> px;
  px.reserve(poly.size());
  for (const auto& p : poly) {
    px.emplace_back(cvRound((p.x() - origin.x()) / cell), cvRound((p.y() - origin.y()) / cell));
  }
  cv::Mat1b inside = cv::Mat1b::zeros(rows, cols), shrunk;
  cv::fillPoly(inside, std::vector<std::vector<cv::Point>>{px}, cv::Scalar(255));
  // Cells whose disc of radius delta lies inside: an erosion by that disc.
  const int R = static_cast<int>(std::floor(delta / cell));
  cv::erode(inside, shrunk, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * R + 1, 2 * R + 1}),
            {-1, -1}, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(shrunk, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return {};
  size_t best = 0;
  for (size_t i = 1; i < contours.size(); ++i)
    if (contours[i].size() > contours[best].size()) best = i;
  std::vector<Eigen::Vector2d> out;
  out.reserve(contours[best].size());
  for (const auto& c : contours[best]) {
    out.emplace_back(origin.x() + c.x * cell, origin.y() + c.y * cell);
  }
  return out;
}

std::vector<Eigen::Vector2d> ResampleClosed(const std::vector<Eigen::Vector2d>& poly, double step) {
  std::vector<Eigen::Vector2d> out;
  const size_t n = poly.size();
  if (n == 0) return out;
  double carry = 0;  // distance along the outline to the next sample
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = poly[i], b = poly[(i + 1) % n];
    const double len = (b - a).norm();
    double s = carry;
    while (s < len) {
      out.push_back(a + (b - a) * (s / len));
      s += step;
    }
    carry = s - len;
  }
  if (out.empty()) out.push_back(poly[0]);
  return out;
}

IcpResult Icp::Align(const std::vector<Eigen::Vector2d>& object_W,
                     const std::vector<Eigen::Vector2d>& hole_W, IcpMode mode,
                     const std::vector<std::vector<Eigen::Vector2d>>& object_inner,
                     const std::vector<std::vector<Eigen::Vector2d>>& hole_inner) const {
  IcpResult res;
  if (object_W.size() < 3 || hole_W.size() < 3) {
    res.rms_m = std::numeric_limits<double>::infinity();
    return res;
  }
  auto src = ResampleClosed(mode == IcpMode::kRobust ? GrowOutline(object_W, p_.grow_m) : object_W,
                            p_.sample_step_m);
  auto tgt = ResampleClosed(hole_W, p_.sample_step_m);
  const Eigen::Vector2d cs = Mean(src), ct = Mean(tgt);
  for (auto& p : src) p -= cs;
  for (auto& p : tgt) p -= ct;
  const NearestGrid grid(tgt, std::max(0.5 * p_.sample_step_m, 2e-4));
  // robust: the outlines' holes too where both sides have some (a through-hole over its
  // pocket's pin tells apart the turns a symmetric outer outline leaves open).
  InnerFit inner, sweep_inner;
  if (mode == IcpMode::kRobust && !object_inner.empty() && !hole_inner.empty()) {
    inner = MakeInnerFit(object_inner, hole_inner, p_.grow_m, p_.sample_step_m, cs, ct);
    sweep_inner.target = inner.target;
    for (size_t i = 0; i < inner.src.size(); i += 3) sweep_inner.src.push_back(inner.src[i]);
    res.inner_points = static_cast<int>(inner.src.size());
  }

  // The fit error over a sweep of angles (centroids aligned): its spread tells symmetry. The
  // sweep only ranks angles and gives the spread, so it uses every third source point (points
  // 3 mm apart); the runs from its minima use every point.
  thread_local std::vector<Eigen::Vector2d> sweep_src;
  sweep_src.clear();
  for (size_t i = 0; i < src.size(); i += 3) sweep_src.push_back(src[i]);
  std::vector<double> sweep(p_.sweep_steps);
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (int k = 0; k < p_.sweep_steps; ++k) {
    sweep[k] = Rms(sweep_src, grid, Rot(2 * M_PI * k / p_.sweep_steps), Eigen::Vector2d::Zero(),
                   &sweep_inner);
    lo = std::min(lo, sweep[k]);
    hi = std::max(hi, sweep[k]);
  }
  res.spread_m = hi - lo;
  res.source = src;
  res.target = tgt;
  res.source.insert(res.source.end(), inner.src.begin(), inner.src.end());
  res.target.insert(res.target.end(), inner.target_points.begin(), inner.target_points.end());
  if (res.spread_m < p_.symmetric_tol_m) {
    res.symmetric = true;
    res.angle_rad = 0;
    res.rms_m = Rms(src, grid, Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero(), &inner);
    return res;
  }
  const std::vector<double> starts = Starts(mode, sweep, p_.robust_starts, object_W, hole_W);
  // paper: point-to-point ICP from 0; robust: point-to-line from every start. The lowest error
  // wins; ties: the smallest rotation.
  const double tie_m = 0.05 * p_.symmetric_tol_m + 1e-5;
  std::vector<Eigen::Vector2d> moved, near;
  Run best;
  // A start within half a sweep step of one already run lies in the same basin (a PCA start
  // next to a sweep minimum): it is skipped.
  const double same_start = M_PI / p_.sweep_steps;
  for (size_t i = 0; i < starts.size(); ++i) {
    const double a0 = starts[i];
    bool seen = false;
    for (size_t j = 0; j < i; ++j) seen = seen || std::abs(WrapPi(a0 - starts[j])) < same_start;
    if (seen) continue;
    const Run r = mode == IcpMode::kPaper
                      ? RunIcp(src, grid, a0, Eigen::Vector2d::Zero(), p_.max_iterations,
                               p_.tolerance_rad, moved, near)
                      : RunPointToLine(src, grid, a0, Eigen::Vector2d::Zero(), p_.max_iterations,
                                       p_.line_tolerance_rad, p_.line_tolerance_m, moved, &inner);
    ++res.starts;
    const bool better = r.rms < best.rms - tie_m ||
                        (r.rms < best.rms + tie_m && std::abs(r.angle) < std::abs(best.angle));
    if (better) best = r;
  }
  res.angle_rad = best.angle;
  res.translation = best.t;
  res.rms_m = best.rms;
  res.iterations = best.iterations;
  return res;
}

}  // namespace kittwin::vision
