// Contour finder: a raised block is a refined "objects" candidate, a pocket in a plate a refined
// "holes" candidate, each with the height step measured; the wrong kind is not refined; a
// through-hole and a pocket's pin are kept as inner outlines.
#include "vision/contour_finder.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "synthetic_scene.h"
#include "vision/edge_detector.h"
#include "vision/pipeline.h"
#include "vision/range_filter.h"

namespace kittwin::vision {
namespace {

using testing::LookDown;

struct Prepared {
  PosedFrame f;
  RangeFilter::Result rf;
  EdgeDetector::Result ed;
};

Prepared Prepare(const testing::Scene& s, const Pose& X) {
  Prepared p;
  Rng rng(1);
  p.f = testing::Render(s, X, testing::NoiseOptions{}, rng);
  const cv::Mat d = cv::Mat(p.f.frame.K.height, p.f.frame.K.width, CV_16UC1, p.f.frame.depth_mm.data());
  p.rf = RangeFilter().Apply(d, p.f.frame.K);
  p.ed = EdgeDetector().Apply(d, p.rf.keep);
  return p;
}

testing::Scene Table() {
  testing::Scene s;
  s.prisms.push_back({{{-0.8, -0.6}, {0.8, -0.6}, {0.8, 0.6}, {-0.8, 0.6}}, {}, -0.05, 0.0});
  return s;
}

TEST(ContourFinderTest, RaisedBlockIsAnObject) {
  auto s = Table();
  s.prisms.push_back({{{-0.03, -0.02}, {0.03, -0.02}, {0.03, 0.02}, {-0.03, 0.02}}, {}, 0.0, 0.03});
  const Pose X = LookDown(0, 0, 0.8);
  const auto p = Prepare(s, X);
  const auto c = ContourFinder().Find(p.ed.kept, p.ed.depth_filled, p.rf.keep, p.f.frame.K, X,
                                      ViewKind::kObjects);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_TRUE(c[0].refined);
  EXPECT_NEAR(c[0].h_in, 0.03, 0.001);
  EXPECT_NEAR(c[0].h_out, 0.0, 0.001);
  // The refined outline covers the block: 60 x 40 mm at 0.77 m, fx ~ 582 px.
  const double px = 0.77 / p.f.frame.K.fx;
  EXPECT_NEAR(cv::contourArea(c[0].outline) * px * px, 0.06 * 0.04, 0.0003);
  // In the holes view the same region is the wrong kind: measured, not refined.
  const auto h = ContourFinder().Find(p.ed.kept, p.ed.depth_filled, p.rf.keep, p.f.frame.K, X,
                                      ViewKind::kHoles);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_FALSE(h[0].refined);
}

TEST(ContourFinderTest, PocketIsAHole) {
  auto s = Table();
  const testing::Ring pocket{{-0.03, -0.02}, {0.03, -0.02}, {0.03, 0.02}, {-0.03, 0.02}};
  s.prisms.push_back({{{-0.1, -0.08}, {0.1, -0.08}, {0.1, 0.08}, {-0.1, 0.08}}, {pocket}, 0.0, 0.03});
  s.prisms.push_back({pocket, {}, 0.0, 0.01});
  const Pose X = LookDown(0, 0, 0.8);
  const auto p = Prepare(s, X);
  const auto c = ContourFinder().Find(p.ed.kept, p.ed.depth_filled, p.rf.keep, p.f.frame.K, X,
                                      ViewKind::kHoles);
  int refined = 0;
  for (const auto& e : c) {
    if (!e.refined) continue;
    ++refined;
    EXPECT_NEAR(e.step(), -0.02, 0.001);
    EXPECT_NEAR(e.h_out, 0.03, 0.001);
  }
  EXPECT_EQ(refined, 1);
}

// A part with a through-hole and a pocket with a pin standing in it: the refined outline keeps
// the hole as an inner outline (the table seen through the part, the pin's top in the pocket).
TEST(ContourFinderTest, HolesOfTheRefinedOutlineAreKept) {
  const testing::Ring hole{{0.0, -0.009}, {0.018, -0.009}, {0.018, 0.009}, {0.0, 0.009}};
  const testing::Ring block{{-0.03, -0.02}, {0.03, -0.02}, {0.03, 0.02}, {-0.03, 0.02}};
  const double px = 0.77 / 583.0;  // metres per pixel at the part's top (fx ~ 583 px)
  {
    auto s = Table();
    s.prisms.push_back({block, {hole}, 0.0, 0.03});
    const Pose X = LookDown(0, 0, 0.8);
    const auto p = Prepare(s, X);
    const auto c = ContourFinder().Find(p.ed.kept, p.ed.depth_filled, p.rf.keep, p.f.frame.K, X,
                                        ViewKind::kObjects);
    int refined = 0;
    for (const auto& e : c) {
      if (!e.refined) continue;
      ++refined;
      ASSERT_EQ(e.inner.size(), 1u);
      EXPECT_NEAR(cv::contourArea(e.inner[0]) * px * px, 0.018 * 0.018, 0.00008);
    }
    EXPECT_EQ(refined, 1);
  }
  {
    auto s = Table();
    s.prisms.push_back({{{-0.1, -0.08}, {0.1, -0.08}, {0.1, 0.08}, {-0.1, 0.08}}, {block}, 0.0, 0.03});
    s.prisms.push_back({block, {}, 0.0, 0.012});
    s.prisms.push_back({hole, {}, 0.0, 0.03});  // the pin, full height
    const Pose X = LookDown(0, 0, 0.8);
    const auto p = Prepare(s, X);
    const auto c = ContourFinder().Find(p.ed.kept, p.ed.depth_filled, p.rf.keep, p.f.frame.K, X,
                                        ViewKind::kHoles);
    int refined = 0;
    for (const auto& e : c) {
      if (!e.refined) continue;
      ++refined;
      ASSERT_EQ(e.inner.size(), 1u);
      EXPECT_NEAR(cv::contourArea(e.inner[0]) * px * px, 0.018 * 0.018, 0.00008);
    }
    EXPECT_EQ(refined, 1);
  }
}

// Something nearer than the near cut (the arm) over half of a block: the region's outer band
// lies partly on it, so the candidate is marked occluded and the pipeline rejects it instead of
// reporting the visible half's centroid.
TEST(ContourFinderTest, ArmOverThePartIsOccluded) {
  auto s = Table();
  s.prisms.push_back({{{-0.03, -0.02}, {0.03, -0.02}, {0.03, 0.02}, {-0.03, 0.02}}, {}, 0.0, 0.03});
  const Pose X = LookDown(0, 0, 0.8);
  const auto free = Prepare(s, X);
  const auto c0 = ContourFinder().Find(free.ed.kept, free.ed.depth_filled, free.rf.keep,
                                       free.f.frame.K, X, ViewKind::kObjects);
  ASSERT_EQ(c0.size(), 1u);
  EXPECT_EQ(c0[0].occluded, 0.0);
  s.prisms.push_back({{{0.005, -0.2}, {0.2, -0.2}, {0.2, 0.2}, {0.005, 0.2}}, {}, 0.30, 0.35});
  Rng rng(1);
  const PosedFrame f = testing::Render(s, X, testing::NoiseOptions{}, rng);
  const auto r = Pipeline().Detect(f, ViewKind::kObjects);
  EXPECT_TRUE(r.detections.empty());
  bool occluded = false;
  for (const auto& j : r.rejected) occluded = occluded || j.rule == "occluded";
  EXPECT_TRUE(occluded);
}

TEST(ContourFinderTest, OpenEdgesAreListed) {
  cv::Mat1b e = cv::Mat1b::zeros(50, 50);
  cv::line(e, {5, 5}, {45, 5}, cv::Scalar(255));
  cv::rectangle(e, {10, 15}, {30, 35}, cv::Scalar(255));
  EXPECT_EQ(ContourFinder::OpenEdges(e, 10).size(), 1u);
}

}  // namespace
}  // namespace kittwin::vision
