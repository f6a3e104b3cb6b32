#include "bench/part_features.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"

namespace kittwin::bench {
namespace {

geometry::Polygon Mm(const std::vector<std::pair<double, double>>& pts) {
  geometry::Polygon p;
  for (const auto& [x, y] : pts) p.outer.emplace_back(x / 1000.0, y / 1000.0);
  return p;
}

const geometry::Polygon kSquare = Mm({{0, 0}, {50, 0}, {50, 50}, {0, 50}});
const geometry::Polygon kEll = Mm({{0, 0}, {70, 0}, {70, 25}, {25, 25}, {25, 60}, {0, 60}});
const geometry::Polygon kBar = Mm({{0, 0}, {100, 0}, {100, 10}, {0, 10}});

TEST(PartFeatures, LargestExtentIsTheDiagonal) {
  EXPECT_NEAR(LargestExtent(kSquare), 0.05 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(LargestExtent(kBar), std::hypot(0.1, 0.01), 1e-9);
}

TEST(PartFeatures, ThinWidthIsAcrossTheMajorAxis) {
  EXPECT_NEAR(ThinWidth(kBar), 0.010, 1e-6);
  EXPECT_NEAR(ThinWidth(Mm({{0, 0}, {60, 0}, {60, 40}, {0, 40}})), 0.040, 1e-6);
  // A square's axes are not defined by its moments: its width lies between side and diagonal.
  EXPECT_GE(ThinWidth(kSquare), 0.050 - 1e-9);
  EXPECT_LE(ThinWidth(kSquare), 0.050 * std::sqrt(2.0) + 1e-9);
}

TEST(PartFeatures, ConcavityIsZeroForConvexAndPositiveForAnEll) {
  EXPECT_NEAR(Concavity(kSquare), 0.0, 1e-12);
  EXPECT_NEAR(Concavity(kBar), 0.0, 1e-12);
  // The L: area 70*25 + 25*35 = 2625 mm^2; hull (0,0) (70,0) (70,25) (25,60) (0,60):
  // 4200 - the triangle (25,60) (70,25) (70,60) of 45*35/2 = 787.5 -> 3412.5 mm^2.
  EXPECT_NEAR(Concavity(kEll), 1.0 - 2625.0 / 3412.5, 1e-9);
  // A hole is missing area: a 50 mm square with a 10 mm square hole.
  geometry::Polygon holed = kSquare;
  holed.holes.push_back(Mm({{20, 20}, {20, 30}, {30, 30}, {30, 20}}).outer);
  EXPECT_NEAR(Concavity(holed), 100.0 / 2500.0, 1e-9);
}

TEST(PartFeatures, SymmetryOrderOfKnownOutlines) {
  EXPECT_EQ(SymmetryOrder(kSquare), 4);
  EXPECT_EQ(SymmetryOrder(kBar), 2);
  EXPECT_EQ(SymmetryOrder(kEll), 1);
  geometry::Polygon disc;
  for (int k = 0; k < 360; ++k) {
    disc.outer.emplace_back(0.02 * std::cos(k * M_PI / 180), 0.02 * std::sin(k * M_PI / 180));
  }
  EXPECT_EQ(SymmetryOrder(disc), 0);
}

TEST(PartFeatures, NearDuplicatesTieInAreaAndHuMoments) {
  // The same square turned and moved is a near duplicate; one 10 % larger is not (area); a
  // rectangle of the same area is not (Hu moments).
  geometry::Polygon turned = Mm({{100, 100}, {135.355, 135.355}, {100, 170.711}, {64.645, 135.355}});
  EXPECT_TRUE(NearDuplicatePair(kSquare, turned));
  const geometry::Polygon larger = Mm({{0, 0}, {52.5, 0}, {52.5, 52.5}, {0, 52.5}});
  EXPECT_FALSE(NearDuplicatePair(kSquare, larger));
  const geometry::Polygon rect = Mm({{0, 0}, {100, 0}, {100, 25}, {0, 25}});
  EXPECT_FALSE(NearDuplicatePair(kSquare, rect));
  EXPECT_EQ(NearDuplicates({kSquare, kEll, turned}), (std::vector<bool>{true, false, true}));
}

TEST(PartFeatures, SetFeaturesKeepsNamesFamiliesAndHeights) {
  const auto f = SetFeatures({{"sq", "plate", kSquare, 0.02}, {"l", "bracket", kEll, 0.025}});
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[1].name, "l");
  EXPECT_EQ(f[1].family, "bracket");
  EXPECT_DOUBLE_EQ(f[1].height_m, 0.025);
  EXPECT_GT(f[1].concavity, 0.2);
  EXPECT_FALSE(f[0].near_duplicate);
}

TEST(PartFeatures, AFootprintWithoutAreaIsRefused) {
  EXPECT_THROW(Concavity(geometry::Polygon{}), InputError);
  EXPECT_THROW(LargestExtent(Mm({{0, 0}, {1, 0}, {2, 0}})), InputError);
}

}  // namespace
}  // namespace kittwin::bench
