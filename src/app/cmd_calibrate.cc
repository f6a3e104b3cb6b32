// `kittwin calibrate --scene FILE --out DIR [--seed S] [--yes]`: the camera's intrinsics and
// hand-eye mount from views of the scene's calibration plate (docs/hardware.md, Calibrating the
// camera). backend: sim runs in the twin (true mount from errors.hand_eye); backend: real moves
// the real arm through the same code after a confirmation. Writes DIR/calibration.yaml,
// report.md, board.png. Bad input exits 2; too few views of the board exits 1.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/command.h"
#include "common/error.h"

#ifdef KITTWIN_HAVE_SIM_BENCH
#include "bench/bench_cli.h"
#include "bench/calibrate_run.h"
#include "scene/scene.h"
#if __has_include("real/real_cell.h")
#include "real/real_cell.h"
#include "real/real_config.h"
#define KITTWIN_CALIBRATE_HAS_REAL 1
#endif
#endif

namespace kittwin::app {
namespace {

struct CalibrateCli {
  std::string scene, out, seed;
  bool yes = false;
};

#ifdef KITTWIN_HAVE_SIM_BENCH
int CalibrateOnRealCell(const CalibrateCli& cli, const scene::Scene& s, uint64_t seed) {
#ifdef KITTWIN_CALIBRATE_HAS_REAL
  const real::RealCellConfig config = real::ParseRealCellConfig(s.hardware);
  real::RealCell cell = real::ConnectRealCell(config, true);
  if (!cli.yes) {
    std::printf("kittwin calibrate: the arm at %s will visit %d views above the plate. "
                "Type yes to start: ", config.arm.host.c_str(), s.calibration.poses);
    std::fflush(stdout);
    std::string line;
    if (!std::getline(std::cin, line) || line != "yes") {
      std::fprintf(stderr, "kittwin calibrate: not confirmed; nothing moved\n");
      return 1;
    }
  }
  bench::CalibrateAndWrite(s, {cell.arm.get(), cell.gripper.get(), cell.camera.get(),
                               cell.clock.get()}, seed, cli.out, std::nullopt);
  cell.arm->Disconnect();
  return 0;
#else
  (void)cli, (void)s, (void)seed;
  throw RuntimeFailure("kittwin calibrate: this build has no real backend (src/real)");
#endif
}
#endif

RunFn SetupCalibrate(CLI::App& app) {
  auto cli = std::make_shared<CalibrateCli>();
  app.add_option("--scene", cli->scene, "Scene file (YAML) with a calibration: section")
      ->required();
  app.add_option("--out", cli->out, "Result directory")->required();
  app.add_option("--seed", cli->seed, "Seed (default: the scene's)");
  app.add_flag("--yes", cli->yes, "backend: real: start without asking");
  return [cli]() -> int {
#ifdef KITTWIN_HAVE_SIM_BENCH
    const scene::Scene s = scene::LoadScene(cli->scene);
    const uint64_t seed = cli->seed.empty() ? s.seed : bench::ParseSeed(cli->seed);
    bench::CalibrationPlanFromScene(s);  // the section is there, before anything moves
    if (s.backend == "real") return CalibrateOnRealCell(*cli, s, seed);
    const bench::CameraCalibration c = bench::CalibrateInTwin(s, seed, cli->out);
    std::printf("kittwin calibrate: %s/calibration.yaml (%zu views; reprojection %.3f px, "
                "hand-eye %.3f mm %.4f deg)\n",
                cli->out.c_str(), c.X_BF_used.size(), c.reprojection_rms_px, c.hand_eye_rms_mm,
                c.hand_eye_rms_deg);
    return 0;
#else
    throw RuntimeFailure("kittwin calibrate: this build has no simulated cell (src/sim)");
#endif
  };
}

}  // namespace

KITTWIN_COMMAND(calibrate, "calibrate",
                "Calibrate the camera (intrinsics, hand-eye) from views of the scene's plate",
                SetupCalibrate);

}  // namespace kittwin::app
