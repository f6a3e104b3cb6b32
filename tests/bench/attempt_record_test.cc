#include "bench/attempt_record.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace kittwin::bench {
namespace {

TEST(AttemptRecord, JsonRoundTripKeepsEveryField) {
  AttemptRecord a;
  a.iteration = 3;
  a.order = 2;
  a.part = 5;
  a.part_name = "no6";
  a.hole = 4;
  a.match_correct = false;
  a.planner = "no_path";
  a.replans = 1;
  a.grasps = 2;
  a.slip_measured_m = {0.001, -0.002};
  a.slip_true_m = {0.0012, -0.0019};
  a.position_error_m = 0.0021;
  a.angle_error_rad = -0.1;
  a.fully_inside = false;
  a.cause = FailureCause::kMismatch;
  a.note = "chose hole 4";
  a.sim_s = 31.5;
  a.wall_s = 1.25;
  a.peak_part_speed_m_s = 7.5;
  a.peak_penetration_m = 0.012;
  a.physics_fault = true;
  a.physics_fault_note = "no6 at 7.5 m/s at t = 3 s";
  const AttemptRecord b = AttemptFromJson(ToJson(a), "test");
  EXPECT_EQ(ToJson(a), ToJson(b));
  EXPECT_EQ(b.cause, FailureCause::kMismatch);
  EXPECT_FALSE(b.success());
  EXPECT_TRUE(b.physics_fault);
  EXPECT_EQ(b.physics_fault_note, a.physics_fault_note);
}

// A log written before the physics watch existed reads as no fault (--resume, kittwin merge); a
// watch field of the wrong type names its key.
TEST(AttemptRecord, OlderLogsWithoutThePhysicsWatchReadAsNoFault) {
  AttemptRecord a;
  a.physics_fault = true;
  nlohmann::json j = ToJson(a);
  for (const char* key :
       {"peak_part_speed_m_s", "peak_penetration_m", "physics_fault", "physics_fault_note"})
    j.erase(key);
  const AttemptRecord b = AttemptFromJson(j, "test");
  EXPECT_FALSE(b.physics_fault);
  EXPECT_EQ(b.peak_part_speed_m_s, 0.0);
  EXPECT_TRUE(b.physics_fault_note.empty());
  j["physics_fault"] = "yes";
  try {
    AttemptFromJson(j, "attempts.jsonl: line 2");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'physics_fault' has the wrong type"),
              std::string::npos);
  }
}

TEST(AttemptRecord, IterationRoundTrip) {
  IterationRecord r;
  r.iteration = 7;
  r.broken = true;
  r.error = "boom";
  r.attempts = 7;
  r.sim_s = 200;
  r.wall_s = 9;
  r.timing_s = {{"physics", 4.5}};
  r.pictures = {"pictures/a.png"};
  r.disturbed = {"No.3", "No.4"};
  EXPECT_EQ(ToJson(IterationFromJson(ToJson(r), "test")), ToJson(r));
  // A log written before the key existed reads as nothing disturbed.
  nlohmann::json old = ToJson(r);
  old.erase("disturbed");
  EXPECT_TRUE(IterationFromJson(old, "test").disturbed.empty());
  old["disturbed"] = "No.3";
  EXPECT_THROW(IterationFromJson(old, "test"), InputError);
}

TEST(AttemptRecord, CauseNamesParseBack) {
  for (FailureCause c : AllFailureCauses()) EXPECT_EQ(*ParseFailureCause(ToString(c)), c);
  EXPECT_EQ(*ParseFailureCause("none"), FailureCause::kNone);
  EXPECT_FALSE(ParseFailureCause("nonsense").has_value());
  EXPECT_EQ(AllFailureCauses().size(), 7u);
}

TEST(AttemptRecord, MissingOrWrongFieldsNameTheKey) {
  nlohmann::json j = ToJson(AttemptRecord{});
  j.erase("hole");
  try {
    AttemptFromJson(j, "file.jsonl: line 3");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3: missing key 'hole'"), std::string::npos);
  }
  j = ToJson(AttemptRecord{});
  j["cause"] = "exploded";
  EXPECT_THROW(AttemptFromJson(j, "x"), InputError);
  j = ToJson(AttemptRecord{});
  j["sim_s"] = "soon";
  EXPECT_THROW(AttemptFromJson(j, "x"), InputError);
}

}  // namespace
}  // namespace kittwin::bench
