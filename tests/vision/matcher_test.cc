// Matcher: parts find their own (slightly larger) pockets by Hu distance + area filter; the
// global mode's one-to-one assignment fixes a case the paper's greedy choice gets wrong; every
// pair's cost is reported. HuDistance on precomputed moments equals cv::matchShapes.
#include "vision/matcher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "common/rng.h"
#include "synthetic_scene.h"
#include "vision/contour_analysis.h"

namespace kittwin::vision {
namespace {

Detection FromRing(int id, ViewKind view, const testing::Ring& r) {
  Detection d;
  d.id = id;
  d.view = view;
  for (const auto& p : r) d.contour_W.emplace_back(p.x(), p.y(), 0.0);
  d.area_m2 = PolygonArea(d.contour_W);
  for (size_t i = 0; i < r.size(); ++i) d.perimeter_m += (r[(i + 1) % r.size()] - r[i]).norm();
  const Eigen::Vector2d c = testing::Centroid(r);
  d.centroid_W = {c.x(), c.y(), 0};
  d.hu = HuMoments(d.contour_W);
  return d;
}

testing::Ring Regular(int n, double r) {
  testing::Ring out;
  for (int i = 0; i < n; ++i)
    out.emplace_back(r * std::cos(2 * M_PI * i / n), r * std::sin(2 * M_PI * i / n));
  return out;
}

TEST(MatcherTest, PartsFindTheirPockets) {
  const auto parts = testing::PaperLikeParts();
  std::vector<Detection> objects, holes;
  for (size_t i = 0; i < parts.size(); ++i) {
    objects.push_back(FromRing(static_cast<int>(i), ViewKind::kObjects,
                               testing::Transform(parts[i].outline, 0.1 * i, 0, 0.3 * i)));
  }
  // Pockets in another order, rotated, grown by the gap.
  for (size_t k = 0; k < parts.size(); ++k) {
    const size_t i = (k * 3 + 2) % parts.size();
    holes.push_back(FromRing(
        static_cast<int>(10 + i), ViewKind::kHoles,
        testing::Transform(testing::Offset(parts[i].outline, 0.00225), 0.1 * k, 0.5, -0.7 * k)));
  }
  for (MatchMode mode : {MatchMode::kPaper, MatchMode::kGlobal}) {
    const auto r = Matcher().Match(objects, holes, mode);
    ASSERT_EQ(r.matches.size(), parts.size()) << ToString(mode);
    for (const auto& m : r.matches) EXPECT_EQ(m.hole, m.object + 10) << ToString(mode);
    EXPECT_EQ(r.pairs.size(), parts.size() * parts.size());
  }
}

TEST(MatcherTest, AreaFilterSeparatesSimilarShapesOfDifferentSize) {
  // Hu moments are scale invariant: without the area filter a small square matches a big pocket.
  const std::vector<Detection> objects{FromRing(0, ViewKind::kObjects, Regular(4, 0.03)),
                                       FromRing(1, ViewKind::kObjects, Regular(4, 0.05))};
  const std::vector<Detection> holes{FromRing(2, ViewKind::kHoles, Regular(4, 0.0535)),
                                     FromRing(3, ViewKind::kHoles, Regular(4, 0.0335))};
  const auto r = Matcher().Match(objects, holes, MatchMode::kPaper);
  ASSERT_EQ(r.matches.size(), 2u);
  EXPECT_EQ(r.matches[0].hole, 3);
  EXPECT_EQ(r.matches[1].hole, 2);
  EXPECT_FALSE(r.pairs[0].area_ok);  // small object, big hole
}

TEST(MatcherTest, GlobalBeatsGreedy) {
  // A pentagon and a hexagon of the same area: their Hu distance is tiny, so the greedy choice
  // of the first object can take the other's pocket; the global assignment (with the area term)
  // gets both right.
  const double rp = 0.04,
               rh = rp * std::sqrt((5 * std::sin(2 * M_PI / 5)) / (6 * std::sin(M_PI / 3)));
  const std::vector<Detection> objects{FromRing(0, ViewKind::kObjects, Regular(6, rh)),
                                       FromRing(1, ViewKind::kObjects, Regular(5, rp * 0.94))};
  const std::vector<Detection> holes{
      FromRing(2, ViewKind::kHoles, testing::Offset(Regular(5, rp * 0.94), 0.00225)),
      FromRing(3, ViewKind::kHoles, testing::Offset(Regular(6, rh), 0.00225))};
  const auto g = Matcher().Match(objects, holes, MatchMode::kGlobal);
  ASSERT_EQ(g.matches.size(), 2u);
  EXPECT_EQ(g.matches[0].hole, 3);
  EXPECT_EQ(g.matches[1].hole, 2);
  // The same cost for both (the paper's greedy choice computes no fit term).
  Matcher::Params hu_only;
  hu_only.fit_weight = 0;
  double total_g = 0;
  for (const auto& m : Matcher(hu_only).Match(objects, holes, MatchMode::kGlobal).matches)
    total_g += m.cost;
  const auto p = Matcher(hu_only).Match(objects, holes, MatchMode::kPaper);
  double total_p = 0;
  for (const auto& m : p.matches) total_p += m.cost;
  EXPECT_LE(total_g, total_p + 1e-12);
}

TEST(MatcherTest, NoHolesNoMatches) {
  const std::vector<Detection> objects{FromRing(0, ViewKind::kObjects, Regular(4, 0.03))};
  const auto r = Matcher().Match(objects, {}, MatchMode::kGlobal);
  EXPECT_TRUE(r.matches.empty());
  EXPECT_TRUE(r.pairs.empty());
}

TEST(MatcherTest, ModesAndParams) {
  EXPECT_EQ(ParseMatchMode("paper"), MatchMode::kPaper);
  EXPECT_THROW(ParseMatchMode("best"), InputError);
  ParamSet s("t: vision");
  s.Set("area_ratio_min", "1.5");
  s.Set("area_ratio_max", "1.2");
  EXPECT_THROW(Matcher::Params::Read(s), InputError);
}

TEST(MatcherTest, HuDistanceEqualsMatchShapes) {
  Rng rng(11);
  std::vector<std::vector<cv::Point2f>> shapes;
  for (int k = 0; k < 24; ++k) {  // random star polygons in mm, 3 to 400 points
    const int n = static_cast<int>(rng.UniformInt(3, 400));
    std::vector<cv::Point2f> c;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n, r = rng.Uniform(5.0, 60.0);
      c.emplace_back(static_cast<float>(r * std::cos(a) + 300),
                     static_cast<float>(r * std::sin(a)));
    }
    shapes.push_back(c);
  }
  shapes.push_back({{0, 0}, {10, 0}, {20, 0}});            // collinear: all moments zero
  shapes.push_back({{0, 0}, {40, 0}, {40, 40}, {0, 40}});  // a square
  shapes.push_back({{0, 0}, {40, 0}, {40, 40.0001f}, {0, 40}});
  for (int method = 1; method <= 3; ++method) {
    for (const auto& a : shapes) {
      for (const auto& b : shapes) {
        const double expected = cv::matchShapes(a, b, method, 0.0);
        const double got = HuDistance(ContourHu(a), ContourHu(b), method);
        if (std::isnan(expected)) {
          EXPECT_TRUE(std::isnan(got));
        } else {
          EXPECT_EQ(got, expected) << "method " << method;
        }
      }
    }
  }
}

}  // namespace
}  // namespace kittwin::vision

namespace kittwin::vision {
namespace {

// The paper cell's two small detailed parts: a 10-tooth gear (tips at 23 mm, roots at 18 mm)
// and a hexagon 48 mm across corners with a 5 mm notch in every side, of about the same area.
testing::Ring SmallGear() {
  testing::Ring r;
  for (int k = 0; k < 10; ++k) {
    const double a = 2 * M_PI * k / 10, d = M_PI / 180;
    for (auto [da, rad] : {std::pair{-10 * d, 0.018}, {-5 * d, 0.023}, {5 * d, 0.023},
                           {10 * d, 0.018}})
      r.emplace_back(rad * std::cos(a + da), rad * std::sin(a + da));
  }
  return r;
}
testing::Ring NotchedHexagon() {
  testing::Ring r;
  for (int k = 0; k < 6; ++k) {
    const Eigen::Vector2d c0(0.024 * std::cos(M_PI / 3 * k), 0.024 * std::sin(M_PI / 3 * k));
    const Eigen::Vector2d c1(0.024 * std::cos(M_PI / 3 * (k + 1)),
                             0.024 * std::sin(M_PI / 3 * (k + 1)));
    r.push_back(c0);
    const Eigen::Vector2d mid = (c0 + c1) / 2, along = (c1 - c0).normalized();
    for (int j = 0; j <= 8; ++j) {  // a half circle of 5 mm into the part
      const double t = M_PI * j / 8;
      r.push_back(mid - along * 0.005 * std::cos(t) - mid.normalized() * 0.005 * std::sin(t));
    }
  }
  return r;
}

// The two small detailed parts (a 10-tooth gear and a notched hexagon of about the same area)
// seen as the overview camera sees them: every outline vertex off by up to 1.5 mm. Their Hu distances to
// the two pockets then nearly tie; the fit term (the radial signatures' difference) separates
// them by more than a millimetre.
TEST(MatcherTest, TheFitTermSeparatesSmallDetailedPartsOfTheSameArea) {
  const testing::Ring shapes[2] = {SmallGear(), NotchedHexagon()};
  Rng rng(7);
  auto jitter = [&](testing::Ring r) {
    for (auto& p : r) p += Eigen::Vector2d(rng.Uniform(-0.0015, 0.0015), rng.Uniform(-0.0015, 0.0015));
    return r;
  };
  int right_fit = 0, right_hu = 0, trials = 0;
  Matcher::Params no_fit;
  no_fit.fit_weight = 0;
  for (int t = 0; t < 20; ++t) {
    std::vector<Detection> objects, holes;
    for (int i : {0, 1}) {
      objects.push_back(FromRing(i, ViewKind::kObjects,
                                 jitter(testing::Transform(shapes[i], 0.1 * i, 0, t))));
      holes.push_back(FromRing(
          10 + i, ViewKind::kHoles,
          jitter(testing::Transform(testing::Offset(shapes[i], 0.00225), 0.1 * i, 0.5, -t))));
    }
    const auto with = Matcher().Match(objects, holes, MatchMode::kGlobal);
    const auto without = Matcher(no_fit).Match(objects, holes, MatchMode::kGlobal);
    ++trials;
    bool ok = with.matches.size() == 2, ok_hu = without.matches.size() == 2;
    for (const auto& m : with.matches) ok = ok && m.hole == m.object + 10;
    for (const auto& m : without.matches) ok_hu = ok_hu && m.hole == m.object + 10;
    right_fit += ok;
    right_hu += ok_hu;
    double fit[2][2] = {{NAN, NAN}, {NAN, NAN}};  // a pair not computed fails below
    for (const auto& pc : with.pairs) {
      EXPECT_GE(pc.fit_rms_m, 0.0);  // computed for every feasible pair in global mode
      fit[pc.object][pc.hole - 10] = pc.fit_rms_m;
    }
    for (int i = 0; i < 2; ++i) EXPECT_LT(fit[i][i] + 0.001, fit[i][1 - i]) << i;
  }
  EXPECT_EQ(right_fit, trials);
  EXPECT_LT(right_hu, trials) << "the case no longer needs the fit term";
}

}  // namespace
}  // namespace kittwin::vision
