// `kittwin bench`: the headless benchmark (docs/benchmark.md). Loads the scene, checks every
// stage's parameters, then runs the iterations (in worker processes with --jobs) and writes the
// results into --out. Bad arguments or a bad scene: a message and exit code 2; exit codes 3
// (iterations broke) and 130 (Ctrl-C; go on with --resume) as RunBench's (docs/benchmark.md).
#include <cstdio>
#include <memory>

#include "app/command.h"
#include "bench/bench_cli.h"
#include "common/error.h"

#ifdef KITTWIN_HAVE_SIM_BENCH
#include "bench/calibration_file.h"
#include "bench/cell_from_scene.h"
#include "bench/scene_check.h"
#include "bench/sim_runner.h"
#include "scene/scene.h"
#endif

namespace kittwin::app {
namespace {

RunFn SetupBench(CLI::App& app) {
  auto cli = std::make_shared<bench::BenchCli>();
  bench::AddBenchOptions(app, *cli, {"paper", "improved"});
  return [cli]() -> int {
#ifdef KITTWIN_HAVE_SIM_BENCH
    scene::LoadOptions lo;
    lo.part_set = cli->parts;
    scene::Scene s = scene::LoadScene(cli->scene, lo);
    bench::CheckOverridesAreRead(s, cli->strategy, cli->set);
    bench::ApplyOverrides(s, cli->set);
    if (!cli->calibration.empty()) {  // checked here, so a bad file names the option
      bench::ReadCalibration(cli->calibration, s, "--calibration");
      s.camera.calibration_file = cli->calibration;
    }
    const uint64_t seed = cli->seed.value_or(s.seed);
    const int iterations = cli->iterations.value_or(s.iterations > 1 ? s.iterations : 50);
    const bench::RunInfo info =
        bench::RunInfoForScene(s, cli->scene, seed, cli->strategy, iterations);
    bench::BenchOptions o = bench::MakeBenchOptions(*cli, info);
    // Built even with --jobs > 1: it checks the strategy, vision and planning parameters once.
    bench::SimRunnerOptions ro;
    ro.strategy = cli->strategy;
    ro.seed = seed;
    ro.frame_dump = VisionFrameDumpFromEnvironment();
    bench::SimIterationRunner runner(s, ro);
    return bench::RunBench(o, &runner);
#else
    throw RuntimeFailure("kittwin bench: this build has no simulated cell (src/sim)");
#endif
  };
}

}  // namespace

KITTWIN_COMMAND(bench, "bench",
                "Run the kitting benchmark in the twin and write the paper's tables (--out DIR)",
                SetupBench);

}  // namespace kittwin::app
