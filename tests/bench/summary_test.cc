#include "bench/summary.h"

#include <gtest/gtest.h>

namespace kittwin::bench {
namespace {

TEST(Wilson, KnownValues) {
  // Reference values of the Wilson score interval, z = 1.959964.
  Interval w = Wilson(8, 10);
  EXPECT_NEAR(w.lo, 0.4902, 1e-4);
  EXPECT_NEAR(w.hi, 0.9433, 1e-4);
  w = Wilson(0, 10);
  EXPECT_DOUBLE_EQ(w.lo, 0.0);
  EXPECT_NEAR(w.hi, 0.2775, 1e-4);
  w = Wilson(10, 10);
  EXPECT_NEAR(w.lo, 0.7225, 1e-4);
  EXPECT_DOUBLE_EQ(w.hi, 1.0);
  // The paper's overall figure 212/278 = 76.26 %.
  w = Wilson(212, 278);
  EXPECT_NEAR(w.lo, 0.7092, 1e-4);
  EXPECT_NEAR(w.hi, 0.8088, 1e-4);
  w = Wilson(0, 0);
  EXPECT_EQ(w.lo, 0.0);
  EXPECT_EQ(w.hi, 1.0);
}

AttemptRecord A(int part, FailureCause cause, bool match_correct = true) {
  AttemptRecord a;
  a.part = part;
  a.part_name = "p" + std::to_string(part);
  a.cause = cause;
  a.match_correct = match_correct;
  a.hole = match_correct ? part : part + 1;
  return a;
}

TEST(Summary, CountsAsThePaperDoes) {
  RunInfo info;
  info.scene = "s.yaml";
  info.scene_name = "s";
  info.seed = 3;
  info.strategy = "paper";
  info.iterations = 1;
  info.part_names = {"p0", "p1"};
  RunLog log;
  IterationRecord r;
  r.iteration = 0;
  r.sim_s = 12.5;
  log.iterations = {r};
  log.attempts = {A(0, FailureCause::kNone),     A(0, FailureCause::kNone),
                  A(0, FailureCause::kPlanner),  A(1, FailureCause::kMismatch, false),
                  A(1, FailureCause::kPosition), A(1, FailureCause::kAngle),
                  A(1, FailureCause::kBroken)};
  log.attempts.back().hole = -1;  // broken before matching
  const auto s = Summarize(info, log);
  EXPECT_EQ(s["attempts"], 7);
  EXPECT_EQ(s["matching"]["total"], 6);  // the broken attempt never matched
  EXPECT_EQ(s["matching"]["correct"], 5);
  EXPECT_EQ(s["planner_failures"], 1);
  // Overall: planner failures left out.
  EXPECT_EQ(s["overall"]["attempts"], 6);
  EXPECT_EQ(s["overall"]["success"], 2);
  // Grasp + place: mismatches left out as well.
  EXPECT_EQ(s["grasp_place"]["attempts"], 5);
  EXPECT_EQ(s["grasp_place"]["success"], 2);
  EXPECT_EQ(s["failures"]["position"], 1);
  EXPECT_EQ(s["failures"]["angle"], 1);
  EXPECT_EQ(s["failures"]["broken"], 1);
  EXPECT_EQ(s["failures"]["grasp_lost"], 0);
  EXPECT_EQ(s["per_part"]["p0"]["overall"]["attempts"], 2);
  EXPECT_EQ(s["per_part"]["p1"]["failures"]["mismatch"], 1);
  EXPECT_DOUBLE_EQ(s["sim_s"].get<double>(), 12.5);
  EXPECT_FALSE(s.contains("wall_s"));
  EXPECT_EQ(s.dump().find("wall"), std::string::npos);
}

TEST(Summary, PartsKnockedOutLaterCountAtTheEndOnly) {
  RunInfo info;
  info.part_names = {"p0", "p1", "p2"};
  info.iterations = 2;
  RunLog log;
  IterationRecord r0, r1;
  r0.iteration = 0;
  r0.attempts = 3;
  r0.disturbed = {"p0"};  // placed, then knocked out by a later attempt
  r1.iteration = 1;
  r1.attempts = 3;
  log.iterations = {r0, r1};
  for (int it = 0; it < 2; ++it)
    for (int p = 0; p < 3; ++p) {
      log.attempts.push_back(A(p, FailureCause::kNone));
      log.attempts.back().iteration = it;
    }
  log.attempts.back().cause = FailureCause::kPlanner;  // iteration 1's last part: no path
  const auto s = Summarize(info, log);
  EXPECT_EQ(s["overall"]["success"], 5);  // each attempt as it ended (the paper's way)
  EXPECT_EQ(s["overall"]["attempts"], 5);
  EXPECT_EQ(s["disturbed"], 1);
  EXPECT_EQ(s["overall_at_end"]["success"], 4);
  EXPECT_EQ(s["overall_at_end"]["attempts"], 5);
  EXPECT_EQ(s["complete_kits"], 0);  // iteration 0 lost p0, iteration 1 never placed p2
  log.iterations[0].disturbed.clear();
  EXPECT_EQ(Summarize(info, log)["complete_kits"], 1);
}

// Physics faults are counted whatever the attempt's cause, overall, by cause and per part; the
// causes and rates do not change.
TEST(Summary, CountsPhysicsFaultsOverallByCauseAndPerPart) {
  RunInfo info;
  info.part_names = {"p0", "p1"};
  RunLog log;
  log.attempts = {A(0, FailureCause::kNone), A(0, FailureCause::kGraspLost),
                  A(1, FailureCause::kGraspLost), A(1, FailureCause::kNone)};
  const auto before = Summarize(info, log);
  EXPECT_EQ(before["physics_faults"]["attempts"], 0);
  log.attempts[0].physics_fault = true;  // placed all the same
  log.attempts[1].physics_fault = true;
  log.attempts[2].physics_fault = true;
  const auto s = Summarize(info, log);
  EXPECT_EQ(s["physics_faults"]["attempts"], 3);
  EXPECT_EQ(s["physics_faults"]["by_cause"]["none"], 1);
  EXPECT_EQ(s["physics_faults"]["by_cause"]["grasp_lost"], 2);
  EXPECT_EQ(s["physics_faults"]["by_cause"]["position"], 0);
  EXPECT_EQ(s["per_part"]["p0"]["physics_faults"], 2);
  EXPECT_EQ(s["per_part"]["p1"]["physics_faults"], 1);
  EXPECT_EQ(s["overall"], before["overall"]);
  EXPECT_EQ(s["failures"], before["failures"]);
}

TEST(Summary, UnknownPartIsAnInputError) {
  RunInfo info;
  info.part_names = {"p0"};
  RunLog log;
  log.attempts = {A(3, FailureCause::kNone)};
  EXPECT_THROW(Summarize(info, log), std::exception);
}

TEST(RunInfo, DifferenceNamesTheField) {
  RunInfo a;
  a.seed = 1;
  RunInfo b = a;
  EXPECT_EQ(a.Difference(b), "");
  b.seed = 2;
  EXPECT_NE(a.Difference(b).find("seed"), std::string::npos);
  EXPECT_EQ(RunInfo::FromJson(a.ToJson(), "x").Difference(a), "");
}

}  // namespace
}  // namespace kittwin::bench
