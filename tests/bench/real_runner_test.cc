// The real cell's iteration (RealIterationRunner) and `kittwin run` with `backend: real`: the
// task over the wire (UrArm + RobotiqGripper against the test peers with the twin behind them),
// the results files with the task's own outcomes and no truth; the CLI connects the real cell
// (never the twin), asks before the first motion, and fails clearly when nothing answers.
#include "bench/real_runner.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <sstream>

#include "../real/peers/wired_twin.h"
#include "bench/results_log.h"
#include "bench/sim_runner.h"
#include "common/file_io.h"
#include "common/rng.h"
#include "real/robotiq_gripper.h"
#include "real/tcp_socket.h"
#include "real/ur_arm.h"

namespace kittwin::bench {
namespace {

namespace fs = std::filesystem;
const char* kCell = "tests/real/peers/rehearsal_cell.yaml";

fs::path TempDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("kittwin_real_runner_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(RealRunnerTest, RecordWithoutTruthKeepsTheTaskOutcome) {
  const scene::Scene s = scene::LoadScene(kCell);
  task::AttemptReport a;
  a.status = task::AttemptStatus::kPlaced;
  a.stage = "done";
  const AttemptRecord r = RecordWithoutTruth(s, a, {});
  EXPECT_EQ(r.cause, FailureCause::kOther);
  EXPECT_EQ(r.position_error_m, -1);
  EXPECT_NE(r.note.find("not scored"), std::string::npos) << r.note;
  a.status = task::AttemptStatus::kPlanner;
  EXPECT_EQ(RecordWithoutTruth(s, a, {}).cause, FailureCause::kPlanner);
  EXPECT_EQ(CauseOf(OperatorVerdict::kInPocket), FailureCause::kNone);
  EXPECT_EQ(CauseOf(OperatorVerdict::kTurned), FailureCause::kAngle);
}

TEST(RealRunnerTest, TheOperatorAnswersByNumberOrWordAndIsAskedAgain) {
  EXPECT_EQ(ParseVerdict("1"), OperatorVerdict::kInPocket);
  EXPECT_EQ(ParseVerdict("  In its   Pocket "), OperatorVerdict::kInPocket);
  EXPECT_EQ(ParseVerdict("corner"), OperatorVerdict::kCornerOut);
  EXPECT_EQ(ParseVerdict("5"), OperatorVerdict::kWrongHole);
  EXPECT_FALSE(ParseVerdict("6").has_value());
  AttemptRecord r;
  r.part_name = "block";
  r.note = "placed at done";
  std::istringstream in("maybe\nturned\n");
  std::ostringstream out;
  EXPECT_EQ(AskOperator(in, out, r), OperatorVerdict::kTurned);
  EXPECT_NE(out.str().find("'maybe' is none of 1-5"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("1 in its pocket, 2 a corner out, 3 turned, 4 dropped, 5 wrong hole"),
            std::string::npos);
  std::istringstream eof("");
  EXPECT_FALSE(AskOperator(eof, out, r).has_value());  // unscored
}

TEST(RealRunnerTest, TheTaskOverTheWireWritesItsOwnOutcomes) {
  const scene::Scene scene = scene::LoadScene(kCell);
  testing::WiredTwin twin(scene);
  RealRunnerOptions o;
  o.seed = scene.seed;
  o.hw = {&twin.arm, &twin.gripper, &twin.camera, &twin.cell.clock()};
  RealIterationRunner runner(scene, o);
  BenchOptions b;
  b.info = RunInfoForScene(scene, kCell, scene.seed, "paper", 1);
  b.out_dir = TempDir("wire");
  b.progress = ProgressMode::kQuiet;
  ASSERT_EQ(RunBench(b, &runner), 0);
  const RunLog log = ReadRunLog(b.out_dir / "attempts.jsonl");
  ASSERT_EQ(log.attempts.size(), 1u);
  ASSERT_EQ(log.iterations.size(), 1u);
  EXPECT_FALSE(log.iterations[0].broken) << log.iterations[0].error;
  const AttemptRecord& r = log.attempts[0];
  EXPECT_EQ(r.part_name, "block");
  EXPECT_EQ(r.position_error_m, -1);  // no truth
  EXPECT_TRUE(r.slip_true_m.empty());
  EXPECT_EQ(r.note.rfind("placed", 0), 0u) << r.note;  // the task's own outcome
  EXPECT_GT(twin.arm.motions_sent(), 2);
  EXPECT_TRUE(fs::exists(b.out_dir / "report.md"));
}

// A cell file: the rehearsal cell with absolute asset paths and these hosts, ports and camera.
fs::path CellFile(const fs::path& dir, int rtde, int script, int modbus, const std::string& cam) {
  std::string y = ReadTextFile(kCell);
  y = std::regex_replace(y, std::regex("\\.\\./\\.\\./\\.\\./assets"),
                         std::string(KITTWIN_SOURCE_DIR) + "/assets");
  y = std::regex_replace(y, std::regex("192\\.168\\.1\\.1[01]"), "127.0.0.1");
  y = std::regex_replace(y, std::regex("rtde_port: 30004"), "rtde_port: " + std::to_string(rtde));
  y = std::regex_replace(y, std::regex("script_port: 30002"),
                         "script_port: " + std::to_string(script));
  y = std::regex_replace(y, std::regex("port: 502"), "port: " + std::to_string(modbus));
  y = std::regex_replace(y, std::regex("device: any"), "device: " + cam);
  const fs::path p = dir / "cell.yaml";
  std::ofstream(p) << y;
  return p;
}

// A one-frame recording in the `kittwin render` folder format.
std::string ReplayFolder(const fs::path& dir) {
  const fs::path f = dir / "frames";
  fs::create_directories(f);
  cv::imwrite((f / "depth.png").string(), cv::Mat(480, 640, CV_16UC1, cv::Scalar(700)));
  std::ofstream(f / "camera.json")
      << R"({"width": 640, "height": 480, "fx": 583, "fy": 579, "cx": 320, "cy": 240})";
  return "replay:" + f.string();
}

int Kittwin(const std::string& args, const fs::path& err, const std::string& stdin_text = "") {
  const std::string cmd = "printf '" + stdin_text + "' | " KITTWIN_BINARY_DIR "/kittwin " + args +
                          " > " + err.string() + ".out 2> " + err.string();
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(RealRunnerTest, RunWithBackendRealConnectsTheCellAndNeverRunsTheTwin) {
  const fs::path d = TempDir("refused");
  int free_port = 0;
  {
    real::TcpListener l(0);
    free_port = l.port();
  }
  const fs::path cell = CellFile(d, free_port, free_port, free_port, ReplayFolder(d));
  const int rc = Kittwin("run --yes --scene " + cell.string() + " --out " + (d / "out").string(),
                         d / "err.txt");
  EXPECT_EQ(rc, 1);
  const std::string err = ReadTextFile(d / "err.txt");
  EXPECT_NE(err.find("127.0.0.1"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(d / "out" / "attempts.jsonl"));
}

TEST(RealRunnerTest, RunAsksBeforeTheFirstMotionAndMovesNothingWithoutYes) {
  const fs::path d = TempDir("ask");
  serve::UrPeerOptions ao;
  ao.q0 << 0, -1.5, 1.5, -1.5, -1.5, 0;
  serve::UrControllerPeer ur(ao);
  serve::RobotiqGripperPeer robotiq({});
  const fs::path cell = CellFile(d, ur.rtde_port(), ur.script_port(), robotiq.port(),
                                 ReplayFolder(d));
  const int rc = Kittwin("run --scene " + cell.string() + " --out " + (d / "out").string(),
                         d / "err.txt", "no\\n");
  EXPECT_EQ(rc, 1);
  EXPECT_NE(ReadTextFile(d / "err.txt").find("not confirmed; nothing moved"), std::string::npos)
      << ReadTextFile(d / "err.txt");
  EXPECT_NE(ReadTextFile(d / "err.txt.out").find("Type yes to start"), std::string::npos);
  EXPECT_EQ(ur.setpoints(), 0);
  EXPECT_EQ(ur.programs().size(), 1u);  // kittwin_control was uploaded: it did connect
}

}  // namespace
}  // namespace kittwin::bench
