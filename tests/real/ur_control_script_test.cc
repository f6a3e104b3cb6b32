// The embedded kittwin_control program: complete, balanced blocks, and the register numbers the
// C++ side uses are the ones the program reads and writes.
#include <gtest/gtest.h>

#include <sstream>

#include "real/ur_control_script.h"

namespace kittwin::real {
namespace {

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a);
}

TEST(UrControlScriptTest, IsOneCompleteProgramWithBalancedBlocks) {
  const std::string script = ControlScript();
  ASSERT_NE(script.find("def kittwin_control():"), std::string::npos);
  std::istringstream in(script);
  int depth = 0, max_depth = 0, defs_at_top = 0;
  for (std::string line; std::getline(in, line);) {
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#') continue;
    auto starts = [&](const char* w) { return t.rfind(w, 0) == 0; };
    if (starts("def ") || starts("thread ") || starts("while ") || starts("if ")) {
      ASSERT_EQ(t.back(), ':') << line;
      if (depth == 0 && starts("def ")) ++defs_at_top;
      ++depth;
    } else if (t == "end") {
      --depth;
      ASSERT_GE(depth, 0) << "unbalanced end";
    } else if (starts("elif ") || t == "else:") {
      ASSERT_GT(depth, 0);
    }
    max_depth = std::max(max_depth, depth);
  }
  EXPECT_EQ(depth, 0);
  EXPECT_EQ(defs_at_top, 1);
  EXPECT_GE(max_depth, 4);
}

TEST(UrControlScriptTest, UsesTheRegistersOfTheCxxSide) {
  const std::string s = ControlScript();
  auto has = [&](const std::string& x) { return s.find(x) != std::string::npos; };
  EXPECT_TRUE(has("read_input_integer_register(" + std::to_string(reg::kInCommandId) + ")"));
  EXPECT_TRUE(has("read_input_integer_register(" + std::to_string(reg::kInCommand) + ")"));
  EXPECT_TRUE(has("read_input_integer_register(" + std::to_string(reg::kInSequence) + ")"));
  EXPECT_TRUE(has("read_input_integer_register(" + std::to_string(reg::kInStreamEnd) + ")"));
  for (int r = reg::kInTarget; r < reg::kInTarget + 6; ++r) {
    EXPECT_TRUE(has("read_input_float_register(" + std::to_string(r) + ")")) << r;
  }
  for (int r :
       {reg::kInAccel, reg::kInServoTime, reg::kInLookahead, reg::kInGain, reg::kInStallTimeout}) {
    EXPECT_TRUE(has("read_input_float_register(" + std::to_string(r) + ")")) << r;
  }
  for (int r : {reg::kOutAckId, reg::kOutStatus, reg::kOutError, reg::kOutHeartbeat}) {
    EXPECT_TRUE(has("write_output_integer_register(" + std::to_string(r) + ",")) << r;
  }
  EXPECT_TRUE(has("servoj(target, 0, 0, t, lookahead, gain)"));
  EXPECT_TRUE(has("stopj("));
  EXPECT_EQ(s.find('@'), std::string::npos);  // nothing left of the CMake template
}

TEST(UrControlScriptTest, StopScriptIsAProgram) {
  const std::string s = StopScript(2.0);
  EXPECT_EQ(s, "def kittwin_stop():\n  stopj(2)\nend\n");
}

}  // namespace
}  // namespace kittwin::real
