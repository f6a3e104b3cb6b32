// DryRunArm: forwards accepted motions to the wrapped arm, writes their URScript, refuses what the
// real backend would refuse.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/file_io.h"
#include "real/dry_run_arm.h"

namespace kittwin::real {
namespace {

// A mirror arm: jumps to the end of every trajectory.
class MirrorArm : public hw::Arm {
 public:
  explicit MirrorArm(const robot::JointVector& q) { state_.q = q; }
  int executed = 0;

 protected:
  hw::ArmState DoGetState() override { return state_; }
  hw::MotionResult DoExecute(const robot::JointTrajectory& t) override {
    ++executed;
    state_.q = t.q.back();
    return {};
  }
  void DoStop() override {}

 private:
  hw::ArmState state_;
};

robot::JointVector Home() {
  robot::JointVector q;
  q << 0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0;
  return q;
}

robot::JointTrajectory Move(const robot::JointVector& a, const robot::JointVector& b, double d) {
  robot::JointTrajectory t;
  t.t_s = {0.0, d};
  t.q = {a, b};
  return t;
}

TEST(DryRunArmTest, RecordsAcceptedMotionsAndRefusesLikeTheRealBackend) {
  MirrorArm sim(Home());
  UrArmConfig c;
  c.limits.max_joint_speed_rad_s = 0.5;
  DryRunArm arm(sim, c);
  robot::JointVector q1 = Home();
  q1[0] += 0.2;
  EXPECT_TRUE(arm.Execute(Move(Home(), q1, 1.0)).ok());
  EXPECT_EQ(sim.executed, 1);
  const hw::MotionResult fast = arm.Execute(Move(q1, Home(), 0.1));  // 2 rad/s
  EXPECT_EQ(fast.status, hw::MotionStatus::kRejected);
  EXPECT_EQ(sim.executed, 1);
  EXPECT_EQ(arm.motions(), 2);
  ASSERT_EQ(arm.refusals().size(), 1u);
  EXPECT_NE(arm.script().find("def kittwin_motion_1():"), std::string::npos);
  EXPECT_NE(arm.script().find("# kittwin_motion_2 REFUSED by the real backend"), std::string::npos);
  const auto dir = std::filesystem::temp_directory_path() / "kittwin_dry_run_arm_test";
  std::filesystem::create_directories(dir);
  arm.WriteScript(dir / "urscript.script");
  EXPECT_EQ(ReadTextFile(dir / "urscript.script"), arm.script());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kittwin::real
