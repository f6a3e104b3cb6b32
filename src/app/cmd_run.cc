// `kittwin run`: one iteration of the benchmark for people who want to watch it: every picture of
// every step kept (DIR/pictures/iteration_<i>/), a video of the colour camera (DIR/camera.mp4)
// and of an outside view (DIR/outside.mp4) made with ffmpeg, the attempt records and the report.
// --dry-run also writes DIR/urscript.script: the URScript the real cell would be sent.
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "app/command.h"
#include "bench/runner.h"
#include "common/error.h"

#ifdef KITTWIN_HAVE_SIM_BENCH
#include "bench/cell_from_scene.h"
#include "bench/sim_runner.h"
#include "real/dry_run_arm.h"
#include "real/real_config.h"
#include "scene/scene.h"
#endif

namespace kittwin::app {
namespace {

struct RunCli {
  std::string scene, out, strategy = "paper";
  std::optional<uint64_t> seed;
  int iteration = 0;
  double fps = 5;
  bool dry_run = false;
  std::vector<std::string> set;
};

int Ffmpeg(const std::string& args) {
  const std::string cmd = "ffmpeg -hide_banner -loglevel error -y " + args;
  return std::system(cmd.c_str());
}

RunFn SetupRun(CLI::App& app) {
  auto cli = std::make_shared<RunCli>();
  app.add_option("--scene", cli->scene, "Scene file (YAML)")->required();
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
  return [cli]() -> int {
#ifdef KITTWIN_HAVE_SIM_BENCH
    scene::Scene s = scene::LoadScene(cli->scene);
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
    bench::SimRunnerOptions ro{cli->strategy, seed, true, cli->fps, {}, {}};
    std::unique_ptr<real::DryRunArm> dry;
    const std::filesystem::path script = std::filesystem::path(cli->out) / "urscript.script";
    if (cli->dry_run) {
      const real::RealCellConfig config = real::ParseRealCellConfig(s.hardware);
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
