// `kittwin serve --scene FILE`: the twin as a controller. The simulated cell of one iteration's
// layout serves RTDE + the script port (the UR), Modbus TCP (the gripper) and the camera's frames
// (camera.device "tcp:127.0.0.1:PORT") on 127.0.0.1, until Ctrl-C or SIGTERM; then it prints
// where every part ended, scored against the twin's truth as `kittwin bench` scores. A cell file
// naming these ports runs `kittwin run` over the wire. Exit 2 for a bad scene.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <thread>

#include "app/command.h"
#include "common/error.h"

#ifdef KITTWIN_HAVE_SIM_BENCH
#include "bench/scoring.h"
#include "real/real_config.h"
#include "scene/layout.h"
#include "serve/served_twin.h"
#endif

namespace kittwin::app {
namespace {

struct ServeCli {
  std::string scene;
  std::optional<uint64_t> seed;
  int iteration = 0;
  int rtde_port = 30004, script_port = 30002, modbus_port = 5020, camera_port = 5021;
};

#ifdef KITTWIN_HAVE_SIM_BENCH
std::atomic<bool> g_stop{false};
extern "C" void OnStopSignal(int) { g_stop = true; }

void PrintTruth(const scene::Scene& s, serve::ServedTwin& twin) {
  physics::World& w = twin.cell().world();
  for (size_t i = 0; i < s.parts.size(); ++i) {
    const int pocket = scene::PocketOfPart(s, static_cast<int>(i));
    if (pocket < 0) continue;
    const bench::PocketScore p =
        bench::ScoreInPocket(s.parts[i], w.TruePartPose(static_cast<int>(i)), s.box.pockets[pocket],
                             w.TruePocketPose(pocket), w.options().margin_m,
                             bench::SymmetryOrderOf(s.parts[i]));
    std::printf("truth: %s %s (position error %.1f mm, angle error %.1f deg)\n",
                s.parts[i].name.c_str(), p.fully_inside ? "in its pocket" : "NOT in its pocket",
                p.position_error_m * 1e3, p.angle_error_rad * 180 / M_PI);
  }
}
#endif

RunFn SetupServe(CLI::App& app) {
  auto cli = std::make_shared<ServeCli>();
  app.add_option("--scene", cli->scene, "Scene or cell file (YAML)")->required();
  app.add_option("--seed", cli->seed, "Seed (default: the scene's)");
  app.add_option("--iteration", cli->iteration, "Which iteration's layout (as in kittwin bench)")
      ->check(CLI::Range(0, 1000000));
  app.add_option("--rtde-port", cli->rtde_port, "RTDE port (0: a free one)")->check(CLI::Range(0, 65535));
  app.add_option("--script-port", cli->script_port, "URScript port (0: a free one)")
      ->check(CLI::Range(0, 65535));
  app.add_option("--modbus-port", cli->modbus_port, "Gripper Modbus TCP port (0: a free one)")
      ->check(CLI::Range(0, 65535));
  app.add_option("--camera-port", cli->camera_port, "Camera frame port (0: a free one)")
      ->check(CLI::Range(0, 65535));
  return [cli]() -> int {
#ifdef KITTWIN_HAVE_SIM_BENCH
    const scene::Scene s = scene::LoadScene(cli->scene);
    serve::ServeOptions o;
    o.seed = cli->seed.value_or(s.seed);
    o.iteration = cli->iteration;
    o.rtde_port = cli->rtde_port;
    o.script_port = cli->script_port;
    o.modbus_port = cli->modbus_port;
    o.camera_port = cli->camera_port;
    if (!s.hardware.values().empty()) o.start_q = real::ParseRealCellConfig(s.hardware).start_joints;
    g_stop = false;
    auto* prev_int = std::signal(SIGINT, OnStopSignal);
    auto* prev_term = std::signal(SIGTERM, OnStopSignal);
    {
      serve::ServedTwin twin(s, o);
      std::printf("kittwin serve: the twin of %s (iteration %d, seed %llu) on 127.0.0.1; in the "
                  "cell file's hardware section:\n  arm: {host: 127.0.0.1, rtde_port: %d, "
                  "script_port: %d}\n  gripper: {host: 127.0.0.1, port: %d}\n  camera: {device: "
                  "\"tcp:127.0.0.1:%d\"}\nCtrl-C ends it.\n",
                  cli->scene.c_str(), o.iteration, static_cast<unsigned long long>(o.seed),
                  twin.rtde_port(), twin.script_port(), twin.modbus_port(), twin.camera_port());
      std::fflush(stdout);
      while (!g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      std::printf("kittwin serve: %d motions executed, %d frames sent\n", twin.motions_executed(),
                  twin.frames_sent());
      PrintTruth(s, twin);
    }
    std::signal(SIGINT, prev_int);
    std::signal(SIGTERM, prev_term);
    return 0;
#else
    throw RuntimeFailure("kittwin serve: this build has no simulated cell (src/sim)");
#endif
  };
}

}  // namespace

KITTWIN_COMMAND(serve, "serve", "Serve the twin as a controller (RTDE, Modbus TCP, frames)",
                SetupServe);

}  // namespace kittwin::app
