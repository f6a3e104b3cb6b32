// TrajectoryToUrScript: the dry-run program holds exactly the setpoints the real backend streams.
#include <gtest/gtest.h>

#include <sstream>

#include "real/motion_guard.h"
#include "real/ur_script_writer.h"

namespace kittwin::real {
namespace {

robot::JointTrajectory Traj() {
  robot::JointTrajectory t;
  t.t_s = {0.0, 0.2, 0.4};
  robot::JointVector q0, q1, q2;
  q0 << 0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0;
  q1 = q0;
  q1[0] = 0.1;
  q2 = q1;
  q2[0] = 0.2;
  t.q = {q0, q1, q2};
  return t;
}

int Count(const std::string& s, const std::string& what) {
  int n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

TEST(UrScriptWriterTest, ServojStyleHasOneLinePerStreamedSetpoint) {
  UrScriptOptions o;
  o.program_name = "motion_7";
  o.comment = "pick part 1\napproach";
  const std::string s = TrajectoryToUrScript(Traj(), o);
  EXPECT_EQ(s.rfind("# pick part 1\n# approach\n", 0), 0u) << s.substr(0, 80);
  EXPECT_NE(s.find("def motion_7():\n"), std::string::npos);
  const size_t n = SampleTrajectory(Traj(), 0.008, 1.0).size();
  EXPECT_EQ(Count(s, "  servoj("), static_cast<int>(n) - 1);
  EXPECT_NE(s.find("servoj([0.200000, -1.570800, 1.570800, -1.570800, -1.570800, 0.000000], 0, "
                   "0, 0.008, 0.1, 300)\n  stopj(2)\nend\n"),
            std::string::npos);
  o.time_scale = 3.0;
  const std::string slow = TrajectoryToUrScript(Traj(), o);
  EXPECT_EQ(Count(slow, "  servoj("),
            static_cast<int>(SampleTrajectory(Traj(), 0.008, 3.0).size()) - 1);
  EXPECT_NE(slow.find("time scale 3"), std::string::npos);
}

TEST(UrScriptWriterTest, MovejStyleOneMovePerKnotLastOneUnblended) {
  UrScriptOptions o;
  o.style = UrScriptOptions::Style::kMovej;
  o.blend_radius_m = 0.02;
  const std::string s = TrajectoryToUrScript(Traj(), o);
  EXPECT_EQ(Count(s, "  movej("), 3);
  EXPECT_EQ(Count(s, "r=0.02)"), 2);
  EXPECT_NE(s.find("r=0)\nend\n"), std::string::npos);
}

TEST(UrScriptWriterTest, EmptyTrajectoryGivesAnEmptyProgram) {
  const std::string s = TrajectoryToUrScript({}, {});
  EXPECT_NE(s.find("def kittwin_motion():"), std::string::npos);
  EXPECT_EQ(Count(s, "servoj("), 0);
  EXPECT_NE(s.find("end\n"), std::string::npos);
}

}  // namespace
}  // namespace kittwin::real
