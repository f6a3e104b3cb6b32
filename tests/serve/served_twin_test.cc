// The twin as a controller: ServedTwin serves the rehearsal cell (one part) on free ports, and
// `kittwin run` with a cell file that names them runs one whole iteration over the wire (RTDE +
// script port, Modbus TCP, the camera's frames). Its attempt is the task's own outcome; scored
// against the served twin's truth it matches the in-process twin's run of the same iteration: the
// same task outcome, the part in the box within 5 mm of where the in-process run left it (the
// wire's 125 Hz stream and measured start joints add that much noise; 2026-12-21: 0.2 mm over
// the wire, 2.9 mm in process, which the scorer counts as in its pocket and as a position miss).
#include "serve/served_twin.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "bench/results_log.h"
#include "bench/runner.h"
#include "bench/scoring.h"
#include "bench/sim_runner.h"
#include "common/file_io.h"
#include "real/net_camera.h"
#include "served_cell_file.h"

namespace kittwin::serve {
namespace {

namespace fs = std::filesystem;
const char* kCell = "tests/real/peers/rehearsal_cell.yaml";

fs::path TempDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("kittwin_served_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path CellFileFor(const ServedTwin& twin, const fs::path& dir) {
  return ServedCellFile(twin, dir, /*raised_caps=*/true);
}

TEST(ServedTwinTest, ServesFramesOfTheSimulatedCamera) {
  const scene::Scene s = scene::LoadScene(kCell);
  ServedTwin twin(s, {});
  real::NetCamera camera("127.0.0.1", twin.camera_port(), 60);
  camera.Open();
  const DepthFrame f = camera.Capture();
  EXPECT_EQ(f.K.width, s.camera.K.width);
  EXPECT_EQ(f.depth_mm.size(), static_cast<size_t>(f.K.width) * f.K.height);
  int valid = 0;
  for (uint16_t d : f.depth_mm) valid += d != 0;
  EXPECT_GT(valid, 1000);
  EXPECT_EQ(camera.Intrinsics().fx, s.camera.K.fx);
  EXPECT_EQ(twin.frames_sent(), 1);  // the intrinsics take no frame
}

TEST(ServedTwinTest, KittwinRunDrivesTheServedTwinThroughAWholeIteration) {
  const scene::Scene file_scene = scene::LoadScene(kCell);
  const fs::path d = TempDir("run");
  ServeOptions o;
  o.seed = file_scene.seed;
  ServedTwin twin(file_scene, o);
  const fs::path cell = CellFileFor(twin, d);
  const scene::Scene s = scene::LoadScene(cell);  // the same caps for both runs
  // The in-process twin's outcome of the same iteration (seed, layout, sensor, task streams).
  bench::AttemptRecord in_process;
  {
    bench::SimIterationRunner runner(s, {"paper", s.seed, false, 0, {}, {}, {}, {}});
    bench::BenchOptions b;
    b.info = bench::RunInfoForScene(s, kCell, s.seed, "paper", 1);
    b.out_dir = d / "twin";
    b.progress = bench::ProgressMode::kQuiet;
    b.picture_iterations = 0;
    ASSERT_EQ(bench::RunBench(b, &runner), 0);
    const bench::RunLog log = bench::ReadRunLog(b.out_dir / "attempts.jsonl");
    ASSERT_EQ(log.attempts.size(), 1u);
    in_process = log.attempts[0];
  }
  // The operator scores it (--score ask, the answer on a pipe): in its pocket.
  const std::string cmd = "printf '1\\n' | " + std::string(KITTWIN_BINARY_DIR) +
                          "/kittwin run --yes --score ask --scene " +
                          cell.string() + " --out " + (d / "wire").string() + " > " +
                          (d / "log.txt").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  ASSERT_EQ(WEXITSTATUS(rc), 0) << ReadTextFile(d / "log.txt");
  const bench::RunLog log = bench::ReadRunLog(d / "wire" / "attempts.jsonl");
  ASSERT_EQ(log.attempts.size(), 1u);
  EXPECT_FALSE(log.iterations[0].broken) << log.iterations[0].error;
  EXPECT_EQ(log.attempts[0].position_error_m, -1);  // kittwin run has no truth
  EXPECT_EQ(log.attempts[0].cause, bench::FailureCause::kNone) << log.attempts[0].note;
  EXPECT_NE(log.attempts[0].note.find("operator: in its pocket"), std::string::npos);
  const auto summary = nlohmann::json::parse(ReadTextFile(d / "wire" / "summary.json"));
  EXPECT_EQ(summary["overall"]["success"], 1);
  EXPECT_NE(ReadTextFile(d / "log.txt").find("where is the part?"), std::string::npos);
  EXPECT_GT(twin.motions_executed(), 2);
  EXPECT_GT(twin.frames_sent(), 2);
  // The served twin's truth.
  physics::World& w = twin.cell().world();
  const int pocket = scene::PocketOfPart(s, 0);
  ASSERT_GE(pocket, 0);
  const bench::PocketScore score = bench::ScoreInPocket(
      s.parts[0], w.TruePartPose(0), s.box.pockets[pocket], w.TruePocketPose(pocket),
      w.options().margin_m, bench::SymmetryOrderOf(s.parts[0]));
  const std::string wire_status = log.attempts[0].note.substr(0, log.attempts[0].note.find(' '));
  EXPECT_EQ(wire_status, in_process.note.substr(0, in_process.note.find(' ')))
      << log.attempts[0].note << " vs " << in_process.note;
  EXPECT_LT(score.position_error_m, 0.02);  // in the box, at its pocket
  EXPECT_NEAR(score.position_error_m, in_process.position_error_m, 0.005);
  std::printf("served twin: %s; truth %s, position error %.2f mm (in-process: %s, %.2f mm); %d "
              "motions, %d frames\n",
              log.attempts[0].note.c_str(), score.fully_inside ? "in its pocket" : "not in it",
              score.position_error_m * 1e3, in_process.success() ? "in its pocket" : "a miss",
              in_process.position_error_m * 1e3, twin.motions_executed(), twin.frames_sent());
}

}  // namespace
}  // namespace kittwin::serve
