#include "bench/suite_report.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "bench/summary.h"
#include "common/error.h"

namespace kittwin::bench {
namespace {

PartFeatures P(const std::string& name, const std::string& family, double size_m, int order = 1,
               bool dup = false) {
  PartFeatures f;
  f.name = name;
  f.family = family;
  f.size_m = size_m;
  f.thin_m = 0.025;
  f.concavity = 0.1;
  f.height_m = 0.022;
  f.symmetry_order = order;
  f.near_duplicate = dup;
  return f;
}

AttemptRecord A(int iteration, int part, FailureCause cause) {
  AttemptRecord a;
  a.iteration = iteration;
  a.part = part;
  a.order = part;
  a.part_name = "p" + std::to_string(part);
  a.cause = cause;
  a.match_correct = cause != FailureCause::kMismatch;
  a.hole = part;
  return a;
}

SuiteSet Set(uint64_t seed, std::vector<FailureCause> causes) {
  SuiteSet s;
  s.seed = seed;
  s.parts = {P("a", "plate", 0.045, 4), P("b", "bracket", 0.085, 1, true)};
  IterationRecord r;
  r.iteration = 0;
  r.pictures = {"pictures/iteration_0/placed_box.png", "pictures/iteration_0/000_x.png"};
  s.log.iterations.push_back(r);
  for (size_t k = 0; k < causes.size(); ++k) s.log.attempts.push_back(A(0, k, causes[k]));
  return s;
}

SuiteInfo Info() {
  SuiteInfo i;
  i.scene = "scenes/paper_cell.yaml";
  i.sets = 2;
  i.set_seed = 10;
  i.count = 2;
  return i;
}

TEST(SuiteReport, BinLabelsAndTheBinOfAValue) {
  EXPECT_EQ(EdgeBinLabels({40, 60}, "mm"),
            (std::vector<std::string>{"< 40 mm", "40-60 mm", ">= 60 mm"}));
  EXPECT_EQ(EdgeBin(39.9, {40, 60}, "mm"), "< 40 mm");
  EXPECT_EQ(EdgeBin(40, {40, 60}, "mm"), "40-60 mm");
  EXPECT_EQ(EdgeBin(75, {40, 60}, "mm"), ">= 60 mm");
  EXPECT_EQ(EdgeBin(0.1, {0.05, 0.15}, ""), "0.05-0.15");
}

TEST(SuiteReport, CountsEveryAttemptPlannerFailuresIncluded) {
  const auto sm = SuiteSummary(
      Info(), {Set(10, {FailureCause::kNone, FailureCause::kPlanner}),
               Set(11, {FailureCause::kNone, FailureCause::kMismatch})});
  EXPECT_EQ(sm["overall"]["attempts"], 4);
  EXPECT_EQ(sm["overall"]["placed"], 2);
  EXPECT_DOUBLE_EQ(sm["overall"]["rate"].get<double>(), 0.5);
  const Interval w = Wilson(2, 4);
  EXPECT_DOUBLE_EQ(sm["overall"]["wilson95"][0].get<double>(), w.lo);
  EXPECT_EQ(sm["overall"]["planner_failures"], 1);
  EXPECT_EQ(sm["overall"]["matching"]["correct"], 3);
  // Families sorted by name: bracket (part b) failed twice, plate (part a) placed twice.
  ASSERT_EQ(sm["families"].size(), 2u);
  EXPECT_EQ(sm["families"][0]["family"], "bracket");
  EXPECT_EQ(sm["families"][0]["placed"], 0);
  EXPECT_EQ(sm["families"][0]["failures"]["planner"], 1);
  EXPECT_EQ(sm["families"][0]["failures"]["mismatch"], 1);
  EXPECT_EQ(sm["families"][1]["placed"], 2);
}

TEST(SuiteReport, FeatureBinsListEveryBinInOrder) {
  const auto sm = SuiteSummary(Info(), {Set(10, {FailureCause::kNone, FailureCause::kAngle})});
  const auto& size = sm["features"]["size"]["bins"];
  ASSERT_EQ(size.size(), 5u);
  EXPECT_EQ(size[0]["bin"], "< 40 mm");
  EXPECT_EQ(size[1]["bin"], "40-60 mm");
  EXPECT_EQ(size[1]["placed"], 1);
  EXPECT_EQ(size[3]["bin"], "80-100 mm");
  EXPECT_EQ(size[3]["attempts"], 1);
  EXPECT_EQ(size[3]["placed"], 0);
  EXPECT_EQ(size[4]["attempts"], 0);
  const auto& sym = sm["features"]["symmetry"]["bins"];
  EXPECT_EQ(sym[3]["bin"], "4");
  EXPECT_EQ(sym[3]["placed"], 1);
  EXPECT_EQ(sm["features"]["near_duplicate"]["bins"][1]["attempts"], 1);
}

TEST(SuiteReport, SetsInAnyOrderGiveTheSameSummary) {
  const SuiteSet a = Set(10, {FailureCause::kNone, FailureCause::kNone});
  const SuiteSet b = Set(11, {FailureCause::kPosition, FailureCause::kNone});
  EXPECT_EQ(SuiteSummary(Info(), {a, b}).dump(), SuiteSummary(Info(), {b, a}).dump());
  const auto sm = SuiteSummary(Info(), {a, b});
  EXPECT_EQ(sm["worst_sets"][0], 11);
  EXPECT_EQ(sm["sets"][1]["pictures"][0], "set-11/pictures/iteration_0/placed_box.png");
  EXPECT_EQ(sm["sets"][1]["pictures"].size(), 1u);
}

TEST(SuiteReport, MarkdownHasEverySectionAndLinksTheWorstSetsPictures) {
  const auto sm = SuiteSummary(Info(), {Set(10, {FailureCause::kNone, FailureCause::kPlanner})});
  const std::string md = SuiteMarkdown(sm);
  for (const char* s : {"| overall | 1 / 2 |", "## Per family", "## Failures by cause per family",
                        "### Size (largest extent)", "### Rotational symmetry order",
                        "### Near-duplicate pair", "## Worst sets",
                        "(set-10/pictures/iteration_0/placed_box.png)", "plots/rate_by_family.svg"}) {
    EXPECT_NE(md.find(s), std::string::npos) << s;
  }
}

TEST(SuiteReport, AnAttemptOfAPartTheSetLacksIsBadInput) {
  SuiteSet s = Set(10, {FailureCause::kNone});
  s.log.attempts.push_back(A(0, 5, FailureCause::kNone));
  EXPECT_THROW(SuiteSummary(Info(), {s}), InputError);
}

TEST(SuiteReport, InfoRoundTripsAndNamesItsDifference) {
  SuiteInfo i = Info();
  i.overrides = {"vision.x=1"};
  EXPECT_EQ(SuiteInfo::FromJson(i.ToJson(), "t").Difference(i), "");
  SuiteInfo j = i;
  j.set_seed = 11;
  EXPECT_EQ(i.Difference(j), "set_seed (10 vs 11)");
  EXPECT_THROW(SuiteInfo::FromJson(nlohmann::json::object(), "t"), InputError);
}

TEST(SuiteReport, WritesTheThreeFiles) {
  const auto dir = std::filesystem::temp_directory_path() / "suite_report_test";
  std::filesystem::remove_all(dir);
  WriteSuiteReport(dir, Info(), {Set(10, {FailureCause::kNone, FailureCause::kNone})});
  EXPECT_TRUE(std::filesystem::exists(dir / "suite.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "suite.md"));
  EXPECT_TRUE(std::filesystem::exists(dir / "plots/rate_by_family.svg"));
}

}  // namespace
}  // namespace kittwin::bench
