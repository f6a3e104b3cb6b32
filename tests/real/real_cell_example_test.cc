// The shipped real cell file, scenes/real_cell.example.yaml, out of the box: its start_joints are
// inside its workspace box, and `kittwin run --dry-run` on it refuses no motion and writes a
// program for every motion whose setpoints respect the cell's joint limits, workspace box and
// speed caps (the script's 6 decimals allow 0.1 % on the speed caps).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <sstream>

#include "common/file_io.h"
#include "real/motion_guard.h"
#include "real/real_config.h"
#include "scene/scene.h"

namespace kittwin::real {
namespace {

namespace fs = std::filesystem;

robot::JointVector Joints(const std::string& list) {
  robot::JointVector q;
  std::stringstream s(list);
  char c;
  for (int j = 0; j < 6; ++j) s >> c >> q[j];
  return q;
}

// Each "def kittwin_motion_N():" block's setpoints: its movej start, then every servoj.
std::vector<std::vector<robot::JointVector>> Programs(const std::string& script) {
  std::vector<std::vector<robot::JointVector>> out;
  std::stringstream in(script);
  const std::regex q(R"(^\s+(movej|servoj)\((\[[^\]]*\]))");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("def kittwin_motion_", 0) == 0) out.emplace_back();
    std::smatch m;
    if (!out.empty() && std::regex_search(line, m, q)) out.back().push_back(Joints(m[2]));
  }
  return out;
}

TEST(RealCellExampleTest, StartJointsAreInsideTheWorkspaceBox) {
  const RealCellConfig c = ParseRealCellConfig(scene::LoadScene("scenes/real_cell.example.yaml").hardware);
  ASSERT_TRUE(c.start_joints.has_value());
  EXPECT_FALSE(CheckSetpoints({*c.start_joints}, 0.008, c.arm.limits).has_value());
}

TEST(RealCellExampleTest, TheDryRunRefusesNothingAndEveryScriptRespectsTheCaps) {
  const fs::path d = fs::temp_directory_path() / ("kittwin_example_dry_" + std::to_string(getpid()));
  fs::remove_all(d);
  const std::string cmd = std::string(KITTWIN_BINARY_DIR) +
                          "/kittwin run --scene scenes/real_cell.example.yaml --dry-run --fps 0 "
                          "--out " + d.string() + " > " + d.string() + ".log 2>&1";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  ASSERT_EQ(WEXITSTATUS(rc), 0) << ReadTextFile(d.string() + ".log");
  const std::string script = ReadTextFile(d / "urscript.script");
  EXPECT_EQ(script.find("REFUSED"), std::string::npos) << script.substr(0, 4000);
  const auto programs = Programs(script);
  EXPECT_GT(programs.size(), 10u);  // the overviews and every part's moves
  RealCellConfig c = ParseRealCellConfig(scene::LoadScene("scenes/real_cell.example.yaml").hardware);
  c.arm.limits.max_joint_speed_rad_s *= 1.001;
  c.arm.limits.max_tcp_speed_m_s *= 1.001;
  for (size_t i = 0; i < programs.size(); ++i) {
    ASSERT_FALSE(programs[i].empty()) << "motion " << i + 1;
    const auto why = CheckSetpoints(programs[i], c.arm.servo_period_s, c.arm.limits);
    EXPECT_FALSE(why.has_value()) << "motion " << i + 1 << ": " << *why;
  }
}

}  // namespace
}  // namespace kittwin::real
