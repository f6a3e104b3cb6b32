// `kittwin run`: one iteration of the benchmark for people who want to watch it: every picture of
// every step kept (DIR/pictures/iteration_<i>/), a video of the colour camera (DIR/camera.mp4)
// and of an outside view (DIR/outside.mp4) made with ffmpeg, the attempt records and the report.
// --dry-run also writes DIR/urscript.script: the URScript the real cell would be sent.
// With `backend: real` (and no --dry-run) it drives the real cell instead (RunOnRealCell): it
// connects, shows the arm's actual joints, asks for a confirmation (--yes skips), runs the task
// from where the arm stands and writes attempts.jsonl and report.md with the task's outcomes
// (--score ask: the operator's answer after each attempt).
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <thread>

#include "app/command.h"
#include "bench/runner.h"
#include "common/error.h"

#ifdef KITTWIN_HAVE_SIM_BENCH
#include "bench/cell_from_scene.h"
#include "bench/sim_runner.h"
#include "bench/real_runner.h"
#include "real/dry_run_arm.h"
#include "real/interrupt_gate.h"
#include "real/real_cell.h"
#include "real/real_config.h"
#include "replay/replay_camera.h"
#include "scene/scene.h"
#endif

namespace kittwin::app {
namespace {

struct RunCli {
  std::string scene, parts, out, strategy = "paper", score = "task";
  std::optional<uint64_t> seed;
  int iteration = 0;
  double fps = 5;
  bool dry_run = false, yes = false;
  std::vector<std::string> set;
};

#ifdef KITTWIN_HAVE_SIM_BENCH
std::atomic<bool> g_interrupted{false};
extern "C" void OnSigint(int) { g_interrupted = true; }

// The operator's go: "yes" on stdin (or --yes). False for anything else, EOF included.
bool Confirmed(const real::RealCell& cell, const real::RealCellConfig& c) {
  const hw::ArmState a = cell.arm->GetState();
  std::printf("kittwin run: the real cell at %s: q [rad] = %.4f %.4f %.4f %.4f %.4f %.4f, "
              "flange [m] = %.3f %.3f %.3f\n"
              "  the arm will move from here (time scale %.2f, joint speed cap %.3f rad/s, "
              "flange speed cap %.3f m/s). Type yes to start: ",
              c.arm.host.c_str(), a.q[0], a.q[1], a.q[2], a.q[3], a.q[4], a.q[5],
              a.X_BF.translation().x(), a.X_BF.translation().y(), a.X_BF.translation().z(),
              c.arm.time_scale, c.arm.limits.max_joint_speed_rad_s, c.arm.limits.max_tcp_speed_m_s);
  std::fflush(stdout);
  std::string line;
  return std::getline(std::cin, line) && line == "yes";
}

// kittwin run on the real cell: ConnectRealCell (the camera "replay:DIR" is a recorded folder),
// the confirmation, the task through an InterruptGate that Ctrl-C closes, the results files.
int RunOnRealCell(const RunCli& cli, const scene::Scene& s, const bench::BenchOptions& o,
                  uint64_t seed) {
  const real::RealCellConfig config = real::ParseRealCellConfig(s.hardware);
  const std::string replay_prefix = "replay:";
  const bool replay = config.camera.device.rfind(replay_prefix, 0) == 0;
  std::unique_ptr<replay::ReplayCamera> replay_camera;
  if (replay) {
    replay_camera = std::make_unique<replay::ReplayCamera>(
        config.camera.device.substr(replay_prefix.size()), true);
  }
  real::RealCell cell = real::ConnectRealCell(config, !replay);
  if (!cli.yes && !Confirmed(cell, config)) {
    std::fprintf(stderr, "kittwin run: not confirmed; nothing moved\n");
    return 1;
  }
  real::InterruptGate gate(*cell.arm, *cell.gripper);
  g_interrupted = false;
  auto* previous = std::signal(SIGINT, OnSigint);
  std::atomic<bool> finished{false};
  std::thread watcher([&] {
    while (!finished) {
      if (g_interrupted) gate.Interrupt();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  hw::RgbdCamera* camera = replay ? static_cast<hw::RgbdCamera*>(replay_camera.get())
                                  : static_cast<hw::RgbdCamera*>(cell.camera.get());
  bench::RealRunnerOptions ro;
  ro.strategy = cli.strategy;
  ro.seed = seed;
  ro.hw = {&gate.arm(), &gate.gripper(), camera, cell.clock.get()};
  ro.X_FC = config.X_FC;
  ro.frame_dump = VisionFrameDumpFromEnvironment();
  if (cli.score == "ask") {
    ro.ask = [](const bench::AttemptRecord& r) { return bench::AskOperator(std::cin, std::cout, r); };
  }
  int rc = 1;
  try {
    bench::RealIterationRunner runner(s, ro);
    rc = bench::RunBench(o, &runner);
  } catch (...) {
    finished = true;
    watcher.join();
    std::signal(SIGINT, previous);
    throw;
  }
  finished = true;
  watcher.join();
  std::signal(SIGINT, previous);
  cell.arm->Disconnect();
  std::printf("kittwin run: %s/report.md (the real cell at %s%s)\n", cli.out.c_str(),
              config.arm.host.c_str(), gate.interrupted() ? "; interrupted, the arm stopped" : "");
  return gate.interrupted() ? 130 : rc;
}
#endif

int Ffmpeg(const std::string& args) {
  const std::string cmd = "ffmpeg -hide_banner -loglevel error -y " + args;
  return std::system(cmd.c_str());
}

RunFn SetupRun(CLI::App& app) {
  auto cli = std::make_shared<RunCli>();
  app.add_option("--scene", cli->scene, "Scene file (YAML)")->required();
  app.add_option("--parts", cli->parts, "Part-set file to run the cell with instead of the scene's (the box is made for it)");
  app.add_option("--out", cli->out, "Result directory")->required();
  app.add_option("--seed", cli->seed, "Seed (default: the scene's)");
  app.add_option("--iteration", cli->iteration, "Which iteration's layout (as in kittwin bench)")
      ->check(CLI::Range(0, 1000000));
  app.add_option("--strategy", cli->strategy, "Kitting strategy")
      ->check(CLI::IsMember({"paper", "improved"}));
  app.add_option("--fps", cli->fps, "Outside view frames per simulated second (0: none)")
      ->check(CLI::Range(0.0, 60.0));
  app.add_flag("--dry-run", cli->dry_run, "Also write the URScript of every motion");
  app.add_option("--set", cli->set, "Override a scene parameter: section.key=value");
  app.add_flag("--yes", cli->yes, "backend real: start without asking for a confirmation");
  app.add_option("--score", cli->score,
                 "backend real: 'task' (the task's outcomes) or 'ask' (the operator after each "
                 "attempt)")
      ->check(CLI::IsMember({"task", "ask"}));
  return [cli]() -> int {
#ifdef KITTWIN_HAVE_SIM_BENCH
    scene::LoadOptions lo;
    lo.part_set = cli->parts;
    scene::Scene s = scene::LoadScene(cli->scene, lo);
    bench::ApplyOverrides(s, cli->set);
    const uint64_t seed = cli->seed.value_or(s.seed);
    const int i = cli->iteration;
    bench::BenchOptions o;
    // Iteration i alone: a run of i + 1 iterations of which this is shard i/(i+1).
    o.info = bench::RunInfoForScene(s, cli->scene, seed, cli->strategy, i + 1);
    o.out_dir = cli->out;
    o.shard = {i, i + 1};
    o.picture_iterations = i + 1;
    o.progress = bench::ProgressMode::kLines;
    if (s.backend == "real" && !cli->dry_run) return RunOnRealCell(*cli, s, o, seed);
    if (cli->score == "ask") {
      throw InputError("option --score: value 'ask' needs backend real without --dry-run (the "
                       "twin scores against its truth), scene " + cli->scene);
    }
    bench::SimRunnerOptions ro;
    ro.strategy = cli->strategy;
    ro.seed = seed;
    ro.keep_every_picture = true;
    ro.outside_fps = cli->fps;
    ro.frame_dump = VisionFrameDumpFromEnvironment();
    std::unique_ptr<real::DryRunArm> dry;
    const std::filesystem::path script = std::filesystem::path(cli->out) / "urscript.script";
    if (cli->dry_run) {
      const real::RealCellConfig config = real::ParseRealCellConfig(s.hardware);
      ro.start_q = config.start_joints;
      ro.wrap_arm = [&dry, config](hw::Arm& arm) -> hw::Arm* {
        dry = std::make_unique<real::DryRunArm>(arm, config.arm);
        return dry.get();
      };
      ro.done = [&dry, script] {
        if (dry) dry->WriteScript(script);
      };
    }
    bench::SimIterationRunner runner(s, ro);
    const int rc = bench::RunBench(o, &runner);
    const std::string pics = cli->out + "/pictures/iteration_" + std::to_string(i);
    if (Ffmpeg("-framerate 2 -pattern_type glob -i '" + pics +
               "/[0-9]*.png' -vf format=yuv420p '" + cli->out + "/camera.mp4'") != 0) {
      std::fprintf(stderr, "kittwin run: ffmpeg could not make camera.mp4\n");
    }
    if (cli->fps > 0 &&
        Ffmpeg("-framerate " + std::to_string(cli->fps) + " -i '" + pics +
               "/outside/%05d.png' -vf format=yuv420p '" + cli->out + "/outside.mp4'") != 0) {
      std::fprintf(stderr, "kittwin run: ffmpeg could not make outside.mp4\n");
    }
    std::printf("kittwin run: %s/report.md, %s/ (camera.mp4, outside.mp4%s)\n", cli->out.c_str(),
                pics.c_str(), cli->dry_run ? ", urscript.script" : "");
    return rc;
#else
    throw RuntimeFailure("kittwin run: this build has no simulated cell (src/sim)");
#endif
  };
}

}  // namespace

KITTWIN_COMMAND(run, "run", "Run one iteration with every picture, videos and the report",
                SetupRun);

}  // namespace kittwin::app
