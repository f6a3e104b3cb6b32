#include "bench/results_files.h"

#include <gtest/gtest.h>

#include "common/file_io.h"

namespace kittwin::bench {
namespace {

namespace fs = std::filesystem;

RunInfo Info() {
  RunInfo info;
  info.scene = "scenes/x.yaml";
  info.scene_name = "x";
  info.seed = 5;
  info.strategy = "paper";
  info.iterations = 1;
  info.part_names = {"No.1", "No.2", "No.3", "No.4", "No.5", "No.6", "No.7"};  // the paper's
  return info;
}

RunLog Log() {
  RunLog log;
  IterationRecord r;
  r.iteration = 0;
  r.sim_s = 100;
  r.wall_s = 4;
  r.timing_s = {{"physics", 2.0}, {"render", 1.0}};
  r.pictures = {"pictures/iteration_0/overview.png"};
  log.iterations = {r};
  for (int p = 0; p < 7; ++p) {
    AttemptRecord a;
    a.part = p;
    a.order = p;
    a.part_name = "No." + std::to_string(p + 1);
    a.match_correct = p != 1;
    a.cause = p == 1 ? FailureCause::kMismatch : p == 6 ? FailureCause::kPosition : FailureCause::kNone;
    a.position_error_m = 0.001 * p;
    a.note = p == 3 ? "a, \"quoted\" note" : "";
    a.wall_s = 0.5;
    log.attempts.push_back(a);
  }
  return log;
}

TEST(ResultsFiles, ReportHasThePapersTablesBesideTheTwins) {
  const RunLog log = Log();
  const auto sm = Summarize(Info(), log);
  const std::string md = ReportMarkdown(Info(), log, sm);
  EXPECT_NE(md.find("## Table 1: matching"), std::string::npos);
  EXPECT_NE(md.find("| correct matches | 6 | 334 |"), std::string::npos);
  EXPECT_NE(md.find("| No.2 | 1 | 9 |"), std::string::npos);  // paper: 9 mismatches on No.2
  EXPECT_NE(md.find("| match, grasp, place | 5 / 7 | 71.43 |"), std::string::npos);
  EXPECT_NE(md.find("212 / 278 | 76.26"), std::string::npos);
  EXPECT_NE(md.find("212 / 262 | 80.92"), std::string::npos);
  EXPECT_NE(md.find("| No.7 | 1 | 13 | 0 | 5 |"), std::string::npos);  // Table 3, No.7
  EXPECT_NE(md.find("| total | 1 | 41 | 0 | 9 |"), std::string::npos);
  EXPECT_NE(md.find("](pictures/iteration_0/overview.png)"), std::string::npos);
  EXPECT_NE(md.find("plots/per_part_success.svg"), std::string::npos);
}

// The failure table counts the physics faults by cause, and a line gives them all.
TEST(ResultsFiles, ReportCountsThePhysicsFaults) {
  RunLog log = Log();
  log.attempts[6].physics_fault = true;  // the position failure
  log.attempts[0].physics_fault = true;  // a placed one
  const auto sm = Summarize(Info(), log);
  const std::string md = ReportMarkdown(Info(), log, sm);
  EXPECT_NE(md.find("| cause | attempts | of which physics faults |"), std::string::npos);
  EXPECT_NE(md.find("| position | 1 | 1 |"), std::string::npos);
  EXPECT_NE(md.find("| mismatch | 1 | 0 |"), std::string::npos);
  EXPECT_NE(md.find("Physics faults: 2 of 7 attempts (1 of them placed)"), std::string::npos);
  EXPECT_NE(AttemptsCsv(log).find(",physics_fault,peak_part_speed_m_s,peak_penetration_m,note\n"),
            std::string::npos);
}

// Seven parts that are not the paper's get no paper column per part: its No.k is not theirs.
TEST(ResultsFiles, OtherPartsGetNoPaperFiguresPerPart) {
  RunInfo info = Info();
  RunLog log = Log();
  for (int p = 0; p < 7; ++p) info.part_names[p] = "n" + std::to_string(p + 1);
  for (auto& a : log.attempts) a.part_name = "n" + std::to_string(a.part + 1);
  const std::string md = ReportMarkdown(info, log, Summarize(info, log));
  EXPECT_NE(md.find("| n2 | 1 | - |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| n2 | 1 | 9 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("The paper's object No.k"), std::string::npos) << md;
}

// The failed attempts grouped by cause, the task's stage and what the planner met, most first,
// with the collision pairs' indices left out and named in the cell's words.
TEST(ResultsFiles, ReportSaysWhereTheFailuresHappened) {
  RunLog log = Log();
  log.attempts[6].note = "placed at done";
  for (int k = 0; k < 2; ++k) {
    AttemptRecord a = log.attempts[0];
    a.cause = FailureCause::kPlanner;
    a.note = "planner at descend_object: collision at step " + std::to_string(5 + k) +
             "/9 (55% of the line) [object_" + std::to_string(2 + k) + " x gripper]";
    log.attempts.push_back(a);
  }
  const auto sm = Summarize(Info(), log);
  const std::string md = ReportMarkdown(Info(), log, sm);
  const size_t planner = md.find(
      "| planner | planner at descend_object | [object_k x gripper] (the hand meets a part on the "
      "table) | 2 |");
  const size_t position = md.find("| position | placed at done | - | 1 |");
  ASSERT_NE(planner, std::string::npos) << md;
  ASSERT_NE(position, std::string::npos);
  EXPECT_LT(planner, position);  // most first
  EXPECT_NE(md.find("| mismatch |  | - | 1 |"), std::string::npos);  // no note: no stage
  EXPECT_GT(md.find("## Where the failures happened"), md.find("## Failure causes"));
}

TEST(ResultsFiles, CsvHasAHeaderAndQuotesFields) {
  const std::string csv = AttemptsCsv(Log());
  int lines = 0;
  for (char c : csv) lines += c == '\n';
  EXPECT_EQ(lines, 8);
  EXPECT_EQ(csv.rfind("iteration,order,part,part_name,hole,", 0), 0u);
  EXPECT_NE(csv.find("\"a, \"\"quoted\"\" note\""), std::string::npos);
}

TEST(ResultsFiles, WallClockOnlyInTimingJson) {
  const fs::path d = fs::temp_directory_path() / ("kittwin_results_files_" + std::to_string(::getpid()));
  fs::remove_all(d);
  WriteResults(d, Info(), Log(), {12.0, 2});
  for (const char* f : {"summary.json", "attempts.csv", "report.md", "timing.json",
                        "plots/per_part_success.svg", "plots/failures.svg",
                        "plots/position_error.svg"}) {
    EXPECT_TRUE(fs::exists(d / f)) << f;
  }
  EXPECT_EQ(ReadTextFile(d / "summary.json").find("wall"), std::string::npos);
  const auto t = nlohmann::json::parse(ReadTextFile(d / "timing.json"));
  EXPECT_DOUBLE_EQ(t["run_wall_s"].get<double>(), 12.0);
  EXPECT_DOUBLE_EQ(t["iterations_wall_s"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(t["real_time_factor"].get<double>(), 25.0);
  EXPECT_DOUBLE_EQ(t["stages"]["physics"]["share"].get<double>(), 0.5);
  EXPECT_EQ(t["jobs"], 2);
  fs::remove_all(d);
}

}  // namespace
}  // namespace kittwin::bench
