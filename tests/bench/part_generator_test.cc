// Generated part sets: the same request gives the same file byte for byte, every family gives
// parts that load and pass the cell's checks within the overall ranges, near_duplicate's pairs
// nearly tie in area and Hu moments, and the checks refuse what the hand, camera or box cannot do.
#include "bench/part_generator.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/error.h"
#include "geometry/polygon_ops.h"
#include "scene/parts.h"
#include "vision/contour_analysis.h"
#include "vision/matcher.h"

namespace kittwin::bench {
namespace {

namespace fs = std::filesystem;

const PartLimits& Limits() {
  static const PartLimits l = LimitsFromScene(scene::LoadScene("scenes/paper_cell.yaml"));
  return l;
}

fs::path Temp(const std::string& name) {
  const fs::path dir = fs::path(KITTWIN_BINARY_DIR) / "tests" / "part_generator_test.d";
  fs::create_directories(dir);
  return dir / name;
}

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Written(const PartGenRequest& r, const std::string& name) {
  WritePartSetFile(GeneratePartSet(r, Limits()), Temp(name));
  return Read(Temp(name));
}

// A w x 1.2 w plate (its principal axis well defined: a square's is any direction).
scene::PartSpec Plate(double w_m) {
  const double x = w_m / 2, y = 0.6 * w_m;
  return scene::MakePartFromOutline("plate", {{{-x, -y}, {x, -y}, {x, y}, {-x, y}}, {}}, 0.02,
                                    0.1, 0.45, false, "test");
}

TEST(PartGenerator, LimitsComeFromTheCell) {
  const PartLimits& l = Limits();
  std::printf("hand opening %.1f mm, close look %.0f mm, focal %.0f px, feature at 15 mm %.2f mm\n",
              l.hand_opening_m * 1000, l.close_look_height_m * 1000, l.focal_px,
              l.MinFeature_m(0.015) * 1000);
  EXPECT_DOUBLE_EQ(l.close_look_height_m, 0.62);  // the scene's strategy.close_look_height_m
  EXPECT_GT(l.hand_opening_m, 0.09);              // the paper's 85 mm cylinder is grasped
  EXPECT_LT(l.hand_opening_m, 0.25);
  EXPECT_GT(l.MinFeature_m(0.015), 0.002);
  EXPECT_LT(l.MinFeature_m(0.015), 0.008);
}

TEST(PartGenerator, TheSameRequestGivesTheSameBytesAndAnotherSeedAnotherSet) {
  const std::string a = Written({"mixed", 9, 2016}, "a.yaml");
  EXPECT_EQ(a, Written({"mixed", 9, 2016}, "b.yaml"));
  EXPECT_NE(a, Written({"mixed", 9, 2017}, "c.yaml"));
}

TEST(PartGenerator, EveryFamilyGivesPartsThatLoadPassTheChecksAndKeepTheRanges) {
  std::vector<std::string> families = PartFamilies();
  families.push_back("mixed");
  for (const std::string& family : families) {
    SCOPED_TRACE(family);
    const GeneratedSet set = GeneratePartSet({family, 6, 7}, Limits());
    std::printf("%-15s %zu parts, %zu draws refused\n", family.c_str(), set.parts.size(),
                set.refusals.size());
    for (const PartRefusal& r : set.refusals) EXPECT_FALSE(r.reason.empty()) << r.name;
    WritePartSetFile(set, Temp(family + ".yaml"));
    const std::vector<scene::PartSpec> parts = scene::LoadPartSet(Temp(family + ".yaml"));
    ASSERT_EQ(parts.size(), 6u);
    for (size_t i = 0; i < parts.size(); ++i) {
      const scene::PartSpec& p = parts[i];
      EXPECT_EQ(p.family, set.parts[i].spec.family);
      if (family != "mixed") {
        EXPECT_EQ(p.family, family);
      }
      EXPECT_EQ(CheckPart(p, Limits()), "") << p.name;
      const double across = geometry::Bounds(p.footprint).sizes().maxCoeff();
      EXPECT_GE(across, 0.025 - 1e-9) << p.name;
      EXPECT_LE(across, 0.110 + 1e-9) << p.name;
      EXPECT_GE(p.height_m, 0.015 - 1e-9) << p.name;
      EXPECT_LE(p.height_m, 0.040 + 1e-9) << p.name;
      const double area_mm2 = geometry::Area(p.footprint) * 1e6;
      EXPECT_NEAR(p.mass_kg * 1000, area_mm2 * p.height_m * 1000 * 1.24e-3 * 0.5, 0.06) << p.name;
      EXPECT_DOUBLE_EQ(p.friction, 0.45);
      if (family == "thin") {
        const double w = geometry::ComputePrincipalAxes(p.footprint).minor_width_m;
        EXPECT_GE(w, 0.020 - 1e-4) << p.name;
        EXPECT_LE(w, 0.030 + 1e-4) << p.name;
      }
    }
    EXPECT_TRUE(CheckPartSet(parts, Limits()).empty());
  }
}

TEST(PartGenerator, MixedDrawsTheFamiliesRoundRobin) {
  const GeneratedSet set = GeneratePartSet({"mixed", 8, 3}, Limits());
  const std::vector<std::string> want = {"convex",         "gear", "letter",         "holed",
                                         "near_symmetric", "thin", "near_duplicate", "near_duplicate"};
  for (size_t i = 0; i < want.size(); ++i) EXPECT_EQ(set.parts[i].spec.family, want[i]) << i;
}

std::vector<Eigen::Vector3d> Contour(const scene::PartSpec& p) {
  std::vector<Eigen::Vector3d> c;
  for (const Eigen::Vector2d& q : p.footprint.outer) c.emplace_back(q.x(), q.y(), 0.0);
  return c;
}

TEST(PartGenerator, NearDuplicatePairsTieInAreaAndNearlyInHuMoments) {
  const GeneratedSet set = GeneratePartSet({"near_duplicate", 8, 11}, Limits());
  double worst_pair = 0, best_other = 1e9;
  for (size_t i = 0; i < set.parts.size(); ++i) {
    const auto hu_i = vision::HuMoments(Contour(set.parts[i].spec));
    for (size_t j = i + 1; j < set.parts.size(); ++j) {
      const auto hu_j = vision::HuMoments(Contour(set.parts[j].spec));
      const double d = vision::HuDistance(hu_i, hu_j, 1);
      if (i % 2 == 0 && j == i + 1) {
        const double a = geometry::Area(set.parts[i].spec.footprint);
        const double b = geometry::Area(set.parts[j].spec.footprint);
        std::printf("pair %zu: area %.0f / %.0f mm^2, Hu distance (I1) %.4f\n", i / 2, a * 1e6,
                    b * 1e6, d);
        EXPECT_NEAR(a / b, 1.0, 0.002);
        EXPECT_EQ(set.parts[i].spec.height_m, set.parts[j].spec.height_m);
        worst_pair = std::max(worst_pair, d);
      } else {
        best_other = std::min(best_other, d);
      }
    }
  }
  std::printf("worst pair %.4f, closest parts of different pairs %.4f\n", worst_pair, best_other);
  // cv::matchShapes I1, as the matcher's default: the paper's closest two parts are 0.013 apart.
  EXPECT_LT(worst_pair, 0.04);
}

TEST(PartGenerator, AnUngraspablePartIsRefusedWithItsReason) {
  const std::string why = CheckPart(Plate(0.150), Limits());
  EXPECT_NE(why.find("ungraspable: 150.0 mm across its principal axis"), std::string::npos) << why;
  EXPECT_EQ(CheckPart(Plate(0.060), Limits()), "");
  scene::PartSpec small = Plate(0.060);
  small.name = "small";
  const std::vector<PartRefusal> r = CheckPartSet({small, Plate(0.150)}, Limits());
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r[0].name, "plate");
}

TEST(PartGenerator, AHoleOrAWebTheCloseLookCannotResolveIsRefused) {
  // A 60 mm plate with a 2 mm hole, and one with a 10 mm hole 1.5 mm from its edge.
  geometry::Polygon plate{{{-0.03, -0.03}, {0.03, -0.03}, {0.03, 0.03}, {-0.03, 0.03}}, {}};
  auto with_hole = [&](double d, double x) {
    geometry::Polygon p = plate;
    geometry::Ring h;
    for (int i = 0; i < 24; ++i)
      h.emplace_back(x + d / 2 * std::cos(-2 * M_PI * i / 24), d / 2 * std::sin(-2 * M_PI * i / 24));
    p.holes.push_back(h);
    return scene::MakePartFromOutline("plate", p, 0.02, 0.05, 0.45, false, "test");
  };
  EXPECT_NE(CheckPart(with_hole(0.002, 0.0), Limits()).find("a hole 2.0 mm across"), std::string::npos);
  EXPECT_NE(CheckPart(with_hole(0.010, 0.0235), Limits()).find("web or neck"), std::string::npos);
  EXPECT_EQ(CheckPart(with_hole(0.010, 0.0), Limits()), "");
}

TEST(PartGenerator, TheCellsOwnPartsPass) {
  const std::vector<scene::PartSpec> parts = scene::LoadPartSet("assets/parts/paper_set.yaml");
  for (const PartRefusal& r : CheckPartSet(parts, Limits()))
    ADD_FAILURE() << r.name << ": " << r.reason;
}

TEST(PartGenerator, BadRequestsNameTheOptionAndValue) {
  auto message = [](const PartGenRequest& r) {
    try {
      GeneratePartSet(r, Limits());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no InputError");
  };
  EXPECT_NE(message({"cogs", 3, 1}).find("option --family: value 'cogs'"), std::string::npos);
  EXPECT_NE(message({"gear", 0, 1}).find("option --count: value '0'"), std::string::npos);
  EXPECT_NE(message({"gear", -4, 1}).find("option --count: value '-4'"), std::string::npos);
  EXPECT_NE(message({"gear", kMaxGeneratedParts + 1, 1}).find("--count"), std::string::npos);
}

TEST(PartGenerator, MeshesAreWrittenAsStl) {
  const GeneratedSet set = GeneratePartSet({"gear", 2, 5}, Limits());
  const fs::path dir = Temp("meshes");
  fs::remove_all(dir);
  WritePartMeshes(set, dir);
  for (const GeneratedPart& p : set.parts) EXPECT_TRUE(fs::exists(dir / (p.spec.name + ".stl")));
}

}  // namespace
}  // namespace kittwin::bench
