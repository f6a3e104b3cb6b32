// `kittwin bench`, `merge` and `vision` on bad command lines: a table of lines, each with its exit
// code and a fragment of its message; and Ctrl-C: a real two-iteration run interrupted, then
// resumed, gives the summary.json of an uninterrupted run byte for byte.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "cli_case.h"
#include "common/pose.h"
#include "frame_format/frame_folder.h"

namespace kittwin::testing {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct LineCase {
  std::string args;
  int exit_code;
  std::string fragment;
};

// A frame of 65535 everywhere looking down, and a normal one looking up.
void WriteFrames(const fs::path& dir) {
  PosedFrame f;
  f.frame.K = {64, 48, 60, 60, 31.5, 23.5};
  f.frame.depth_mm.assign(64 * 48, 0xFFFF);
  f.X_WC = PoseFromXyzRpy(0.6, 0, 0.8, M_PI, 0, 0);  // z axis down
  fs::create_directories(dir / "beyond");
  frame_format::WriteFrameFolder(dir / "beyond", f);
  f.frame.depth_mm.assign(64 * 48, 800);
  f.X_WC = PoseFromXyzRpy(0.6, 0, 0.8, 0, 0, 0);  // z axis up
  fs::create_directories(dir / "up");
  frame_format::WriteFrameFolder(dir / "up", f);
}

TEST(CmdBench, BadCommandLinesExitWithTheirCodeAndMessage) {
  const fs::path dir = TempDir("bench_lines");
  WriteFrames(dir);
  const std::string good = "bench --scene scenes/paper_cell.yaml --iterations 1 --progress quiet ";
  const std::string out = " --out " + (dir / "run").string();
  const std::vector<LineCase> cases = {
      {good + "--seed -1" + out, 2, "--seed"},
      {good + "--seed 99999999999999999999" + out, 2, "not a non-negative integer below 2^64"},
      {good + "--seed 12abc" + out, 2, "--seed"},
      {good + "--strategy paper --set strategy.max_grasps=-5" + out, 2, "is not read"},
      {good + "--strategy paper --set strategy.max_grasps=abc" + out, 2,
       "strategy.paper.max_grasps"},
      {good + "--strategy paper --set strategy.improved.max_grasps=4" + out, 2,
       "read by --strategy improved only"},
      {good + "--strategy improved --set strategy.max_grasps=abc" + out, 2, "not an integer"},
      {good + "--set vision.nearcut_m=0.5" + out, 2, "nearcut_m"},
      {good + "--set physics.step_s=0" + out, 2, "step_s"},
      {good + "--jobs 0" + out, 2, "--jobs"},
      {good + "--out /proc/kittwin_no_such_dir/x", 2, "cannot create directory"},
      {good + "--out /sys/kernel", 2, "cannot write there"},
      {"merge " + (dir / "nothing").string() + " --out " + (dir / "m").string(), 2, "run.json"},
      {"vision --depth " + (dir / "beyond/depth.png").string() + " --camera " +
           (dir / "beyond/camera.json").string() + " --out " + (dir / "v1").string(),
       0, "beyond the sensor's range"},
      {"vision --depth " + (dir / "up/depth.png").string() + " --camera " +
           (dir / "up/camera.json").string() + " --out " + (dir / "v2").string(),
       0, "does not look down"},
  };
  for (const LineCase& c : cases) {
    SCOPED_TRACE(c.args);
    fs::remove_all(dir / "run");
    const CliResult r = RunKittwin(c.args);
    EXPECT_EQ(r.exit_code, c.exit_code) << r.output;
    EXPECT_NE(r.output.find(c.fragment), std::string::npos) << r.output;
  }
  fs::remove_all(dir);
}

bool HasCompleteIteration(const fs::path& log) {
  return Read(log).find("\"type\":\"iteration\"") != std::string::npos;
}

TEST(CmdBench, InterruptedRunResumesToTheSameSummary) {
  const fs::path dir = TempDir("bench_sigint");
  // tests/scenes/minimal.yaml without its test-only vision keys: two parts, quick iterations.
  const fs::path scene =
      WriteScene("tests/scenes/minimal.yaml", {{"  nested: {a: 1, b: [0.1, 0.2, 0.3]}\n", ""}}, dir,
                 "two_parts.yaml");
  const std::string args =
      "bench --scene " + scene.string() + " --iterations 2 --pictures 0 --progress quiet --out ";
  ASSERT_EQ(RunKittwin(args + (dir / "clean").string()).exit_code, 0);
  const fs::path cut = dir / "cut";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string cmd = "exec " + std::string(KITTWIN_BINARY_DIR) + "/kittwin " + args +
                            cut.string() + " > " + (dir / "said.txt").string() + " 2>&1";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Ctrl-C once iteration 0 is complete, while iteration 1 runs.
  for (int k = 0; k < 3000 && !HasCompleteIteration(cut / "attempts.jsonl"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  const std::string said = Read(dir / "said.txt");
  if (WEXITSTATUS(status) == 0) {
    GTEST_SKIP() << "the run ended before the interrupt arrived: " << said;
  }
  EXPECT_EQ(WEXITSTATUS(status), 130) << said;
  EXPECT_NE(said.find("interrupted: 1 of 2 iterations complete"), std::string::npos) << said;
  EXPECT_NE(said.find("--resume"), std::string::npos) << said;
  EXPECT_FALSE(fs::exists(cut / "summary.json"));
  const CliResult resumed = RunKittwin(args + cut.string() + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(Read(dir / "clean/summary.json"), Read(cut / "summary.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace kittwin::testing
