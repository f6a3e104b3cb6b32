#include "vision/matcher.h"

#include <cfloat>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "vision/hungarian.h"
#include "vision/icp.h"

namespace kittwin::vision {
namespace {

std::vector<cv::Point2f> Millimetres(const Detection& d, double grow_m) {
  std::vector<cv::Point2f> out;
  if (d.contour_W.empty()) return out;
  std::vector<Eigen::Vector2d> poly;
  poly.reserve(d.contour_W.size());
  for (const auto& p : d.contour_W) poly.push_back(p.head<2>() - d.centroid_W.head<2>());
  if (grow_m > 0) poly = GrowOutline(poly, grow_m);
  out.reserve(poly.size());
  for (const auto& p : poly) {
    out.emplace_back(static_cast<float>(p.x() * 1000), static_cast<float>(p.y() * 1000));
  }
  return out;
}

}  // namespace

std::vector<double> RadialSignature(const std::vector<cv::Point2f>& contour) {
  std::vector<double> r(kSignatureBins, 0.0);
  if (contour.size() < 3) return {};
  // The outline is walked in 0.5 mm steps; a bin no step fell in (a short arc near the
  // centroid) takes the larger of its neighbours.
  const size_t n = contour.size();
  for (size_t k = 0; k < n; ++k) {
    const cv::Point2f a = contour[k], b = contour[(k + 1) % n];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int steps = std::max(1, static_cast<int>(std::ceil(len / 0.5)));
    for (int t = 0; t < steps; ++t) {
      const double u = static_cast<double>(t) / steps;
      const double x = a.x + u * (b.x - a.x), y = a.y + u * (b.y - a.y);
      double ang = std::atan2(y, x);
      if (ang < 0) ang += 2 * M_PI;
      const int bin = std::min(kSignatureBins - 1,
                               static_cast<int>(ang / (2 * M_PI) * kSignatureBins));
      r[bin] = std::max(r[bin], std::hypot(x, y));
    }
  }
  std::vector<double> filled = r;
  for (int k = 0; k < kSignatureBins; ++k) {
    if (r[k] > 0) continue;
    filled[k] = std::max(r[(k + kSignatureBins - 1) % kSignatureBins], r[(k + 1) % kSignatureBins]);
  }
  return filled;
}

double SignatureDistance(const std::vector<double>& a, const std::vector<double>& b) {
  KITTWIN_DEMAND(a.size() == b.size() && !a.empty());
  // sum_k (a[k+s] - b[k])^2 = |a|^2 + |b|^2 - 2 (a * b)[s], the circular cross-correlation
  // for every shift s at once by the DFT.
  const int n = static_cast<int>(a.size());
  cv::Mat A(1, n, CV_64F, const_cast<double*>(a.data())), B(1, n, CV_64F,
                                                             const_cast<double*>(b.data()));
  cv::Mat FA, FB, prod, corr;
  cv::dft(A, FA, cv::DFT_COMPLEX_OUTPUT);
  cv::dft(B, FB, cv::DFT_COMPLEX_OUTPUT);
  cv::mulSpectrums(FA, FB, prod, 0, /*conjB=*/true);
  cv::dft(prod, corr, cv::DFT_INVERSE | cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);
  double best_corr = 0;
  cv::minMaxLoc(corr, nullptr, &best_corr);
  const double sum = A.dot(A) + B.dot(B) - 2 * best_corr;
  return std::sqrt(std::max(0.0, sum) / n);
}

std::array<double, 7> ContourHu(const std::vector<cv::Point2f>& contour) {
  std::array<double, 7> hu{};
  cv::HuMoments(cv::moments(contour), hu.data());
  return hu;
}

double HuDistance(const std::array<double, 7>& ma, const std::array<double, 7>& mb, int method) {
  // OpenCV 4's cv::matchShapes after its two HuMoments calls, term by term.
  KITTWIN_DEMAND(method >= 1 && method <= 3);
  const double eps = 1.e-5;
  double result = 0;
  bool anyA = false, anyB = false;
  for (int i = 0; i < 7; i++) {
    double ama = std::fabs(ma[i]);
    double amb = std::fabs(mb[i]);
    if (ama > 0) anyA = true;
    if (amb > 0) anyB = true;
    const int sma = ma[i] > 0 ? 1 : (ma[i] < 0 ? -1 : 0);
    const int smb = mb[i] > 0 ? 1 : (mb[i] < 0 ? -1 : 0);
    if (ama > eps && amb > eps) {
      if (method == 1) {
        ama = 1. / (sma * std::log10(ama));
        amb = 1. / (smb * std::log10(amb));
        result += std::fabs(-ama + amb);
      } else if (method == 2) {
        ama = sma * std::log10(ama);
        amb = smb * std::log10(amb);
        result += std::fabs(-ama + amb);
      } else {
        ama = sma * std::log10(ama);
        amb = smb * std::log10(amb);
        const double mmm = std::fabs((ama - amb) / ama);
        if (result < mmm) result = mmm;
      }
    }
  }
  // Exactly one contour with all moments zero: a false 0, OpenCV returns DBL_MAX.
  if (anyA != anyB) result = DBL_MAX;
  return result;
}

const char* ToString(MatchMode mode) { return mode == MatchMode::kPaper ? "paper" : "global"; }

MatchMode ParseMatchMode(const std::string& text) {
  if (text == "paper") return MatchMode::kPaper;
  if (text == "global") return MatchMode::kGlobal;
  throw InputError("match mode '" + text + "' is not one of: paper, global");
}

Matcher::Params Matcher::Params::Read(const ParamSet& s) {
  Params p;
  p.hu_method = s.Int("hu_method", p.hu_method, 1, 3);
  p.area_ratio_min = s.Double("area_ratio_min", p.area_ratio_min, 0.0, 100.0);
  p.area_ratio_max = s.Double("area_ratio_max", p.area_ratio_max, 0.0, 100.0);
  if (p.area_ratio_max < p.area_ratio_min) {
    throw InputError(s.context() + ": key 'area_ratio_max' must be >= area_ratio_min");
  }
  p.area_weight = s.Double("area_weight", p.area_weight, 0.0, 1000.0);
  p.expected_gap_m = s.Double("expected_gap_m", p.expected_gap_m, 0.0, 0.1);
  p.grow_objects = s.Bool("grow_objects", p.grow_objects);
  p.fit_weight = s.Double("fit_weight", p.fit_weight, 0.0, 1000.0);
  return p;
}

MatchResult Matcher::Match(const std::vector<Detection>& objects,
                           const std::vector<Detection>& holes, MatchMode mode) const {
  MatchResult r;
  const int n = static_cast<int>(objects.size()), m = static_cast<int>(holes.size());
  std::vector<std::vector<cv::Point2f>> om(n), hm(m);
  const double grow = p_.grow_objects ? p_.expected_gap_m : 0.0;
  for (int i = 0; i < n; ++i) om[i] = Millimetres(objects[i], grow);
  for (int j = 0; j < m; ++j) hm[j] = Millimetres(holes[j], 0.0);
  // Hu moments once per outline (cv::matchShapes would compute both for every pair).
  std::vector<std::array<double, 7>> ohu(n), hhu(m);
  for (int i = 0; i < n; ++i)
    if (om[i].size() >= 3) ohu[i] = ContourHu(om[i]);
  for (int j = 0; j < m; ++j)
    if (hm[j].size() >= 3) hhu[j] = ContourHu(hm[j]);
  // The fit term's radial signatures (global mode only), once per outline.
  const bool fit = mode == MatchMode::kGlobal && p_.fit_weight > 0;
  std::vector<std::vector<double>> osig(n), hsig(m);
  if (fit) {
    for (int i = 0; i < n; ++i) osig[i] = RadialSignature(om[i]);
    for (int j = 0; j < m; ++j) hsig[j] = RadialSignature(hm[j]);
  }
  Eigen::MatrixXd hu(n, m), cost(n, m);
  std::vector<std::vector<bool>> ok(n, std::vector<bool>(m, false));
  for (int i = 0; i < n; ++i) {
    const Detection& o = objects[i];
    // Expected hole area: the object's outline grown by the gap (Steiner's formula).
    const double g = p_.expected_gap_m;
    const double expected =
        o.area_m2 > 0 ? (o.area_m2 + o.perimeter_m * g + M_PI * g * g) / o.area_m2 : 1.0;
    for (int j = 0; j < m; ++j) {
      PairCost pc;
      pc.object = o.id;
      pc.hole = holes[j].id;
      pc.hu_distance = (om[i].size() >= 3 && hm[j].size() >= 3)
                           ? HuDistance(ohu[i], hhu[j], p_.hu_method)
                           : kForbidden;
      if (!std::isfinite(pc.hu_distance)) pc.hu_distance = kForbidden;
      pc.area_ratio = o.area_m2 > 0 ? holes[j].area_m2 / o.area_m2 : 0;
      pc.area_ok = pc.area_ratio >= p_.area_ratio_min && pc.area_ratio <= p_.area_ratio_max;
      pc.cost = pc.hu_distance +
                p_.area_weight * std::abs(std::log(std::max(pc.area_ratio, 1e-9) / expected));
      if (fit && pc.area_ok && pc.hu_distance < kForbidden && !osig[i].empty() &&
          !hsig[j].empty()) {
        const double fit_mm = SignatureDistance(osig[i], hsig[j]);  // the outlines are in mm
        pc.fit_rms_m = fit_mm / 1000;
        pc.cost += p_.fit_weight * fit_mm;
      }
      hu(i, j) = pc.hu_distance;
      cost(i, j) = pc.area_ok ? pc.cost : kForbidden;
      ok[i][j] = pc.area_ok;
      r.pairs.push_back(pc);
    }
  }
  if (mode == MatchMode::kPaper) {
    std::vector<bool> taken(m, false);
    for (int i = 0; i < n; ++i) {
      int best = -1;
      for (int j = 0; j < m; ++j) {
        if (taken[j] || !ok[i][j]) continue;
        if (best < 0 || hu(i, j) < hu(i, best)) best = j;
      }
      if (best >= 0) {
        taken[best] = true;
        r.matches.push_back({objects[i].id, holes[best].id, r.pairs[i * m + best].cost});
      }
    }
  } else {
    const std::vector<int> a = SolveAssignment(cost);
    for (int i = 0; i < n; ++i) {
      if (a[i] >= 0) r.matches.push_back({objects[i].id, holes[a[i]].id, cost(i, a[i])});
    }
  }
  return r;
}

}  // namespace kittwin::vision
