#include "bench/sim_runner.h"

#include <chrono>
#include <optional>

#include "bench/cell_from_scene.h"
#include "bench/iteration_pictures.h"
#include "bench/iteration_scorer.h"
#include "bench/outside_video.h"
#include "bench/scene_check.h"
#include "bench/timed_ports.h"
#include "common/elapsed.h"
#include "common/log.h"
#include "render/renderer.h"
#include "robot/urdf_loader.h"
#include "scene/layout.h"
#include "sim/cell_errors.h"
#include "sim/sim_camera.h"
#include "sim/sim_cell.h"
#include "task/kitting_task.h"
#include "task/planning_motion.h"
#include "task/vision_perception.h"

namespace kittwin::bench {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

RunInfo RunInfoForScene(const scene::Scene& scene, const std::string& scene_arg, uint64_t seed,
                        const std::string& strategy, int iterations) {
  RunInfo info;
  info.scene = scene_arg;
  info.scene_name = scene.name;
  info.seed = seed;
  info.strategy = strategy;
  info.iterations = iterations;
  for (const auto& p : scene.parts) info.part_names.push_back(p.name);
  info.part_set = scene.part_set_file.string();
  return info;
}

namespace {

// The cell without the robot: the placed-box picture leaves the arm out.
std::vector<render::PosedMesh> CellWithoutRobot(const physics::World& world) {
  std::vector<render::PosedMesh> meshes;
  for (const auto& b : world.VisualBodies())
    if (!b.robot) meshes.push_back({b.mesh, b.X_WM, b.rgb});
  return meshes;
}

// Both observers of the task, in this order: the pictures, then the scorer.
class Observers : public task::TaskObserver {
 public:
  Observers(task::TaskObserver& a, task::TaskObserver& b) : a_(a), b_(b) {}
  void OnFrame(const std::string& step, const PosedFrame& f) override {
    a_.OnFrame(step, f);
    b_.OnFrame(step, f);
  }
  void OnEvent(task::TaskEvent e, const task::AttemptReport& r) override {
    a_.OnEvent(e, r);
    b_.OnEvent(e, r);
  }
  void OnMatched(const task::TaskReport& overviews) override {
    a_.OnMatched(overviews);
    b_.OnMatched(overviews);
  }
  void OnAttempt(const task::AttemptReport& r) override {
    a_.OnAttempt(r);
    b_.OnAttempt(r);
  }

 private:
  task::TaskObserver &a_, &b_;
};

}  // namespace

struct SimIterationRunner::Impl {
  scene::Scene scene;
  SimRunnerOptions options;
  robot::RobotModel arm, gripper;
  physics::WorldOptions world_options;
  std::shared_ptr<render::Renderer> renderer;
};

SimIterationRunner::SimIterationRunner(const scene::Scene& scene, const SimRunnerOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->scene = scene;
  impl_->options = options;
  impl_->arm = robot::LoadUrdf(scene.arm_urdf);
  impl_->gripper = robot::LoadUrdf(scene.gripper_urdf);
  impl_->world_options = physics::WorldOptions::FromParams(scene.physics);
  // Everything `kittwin validate` checks, once, before the first iteration.
  CheckSceneForRun(scene, options.strategy, options.seed);
}

SimIterationRunner::~SimIterationRunner() = default;

IterationOutcome SimIterationRunner::Run(int iteration, const fs::path& run_dir,
                                         const fs::path& picture_dir, AttemptSink& sink) {
  const auto t_start = Clock::now();
  const scene::Scene& scene = impl_->scene;
  const Rng it = Rng::ForIteration(impl_->options.seed, static_cast<uint64_t>(iteration));
  Rng layout_rng = it.Derive("layout");
  const scene::Layout layout = scene::SampleLayout(scene, layout_rng);
  sim::SimCell cell(scene, layout, impl_->arm, impl_->gripper, impl_->world_options);
  if (impl_->options.start_q) cell.arm().ResetTo(*impl_->options.start_q);
  if (!impl_->renderer) impl_->renderer = std::make_shared<render::Renderer>();
  scene::CameraSpec true_camera = scene.camera;  // the mount as built (errors.hand_eye)
  true_camera.X_FC = sim::TrueCameraMount(scene, impl_->options.seed);
  sim::SimCamera sim_camera(cell.world(), true_camera, it.Derive("sensor"), {}, &cell.clock(),
                            impl_->renderer);
  StageTimes times;
  TimedCamera camera(sim_camera, times.render);
  task::VisionPerception vision(scene.vision, impl_->options.frame_dump);
  TimedPerception perception(vision, times.vision);
  const task::CellDescription desc = CellFromScene(scene);
  task::PlanningMotion planning(desc);
  TimedMotion motion(planning, times.planning);
  const task::StrategyParams params =
      task::StrategyParams::FromParamSet(impl_->options.strategy, scene.strategy);
  hw::Arm* arm = &cell.arm();
  if (impl_->options.wrap_arm) arm = impl_->options.wrap_arm(cell.arm());
  task::KittingTask task(desc, params, {arm, &cell.gripper(), &camera, &cell.clock()}, perception,
                         motion);
  std::optional<OutsideVideo> video;  // kittwin run: every 1/fps of simulated time
  if (impl_->options.outside_fps > 0 && !picture_dir.empty()) {
    video.emplace(scene, cell.world(), impl_->renderer, run_dir / picture_dir / "outside",
                  impl_->options.outside_fps);
    cell.clock().AddController([&video](double t) { video->OnStep(t); });
  }
  IterationPictures pictures(vision, run_dir, picture_dir, impl_->options.keep_every_picture);
  IterationScorer scorer(scene, cell.world(), sink);
  pictures.verdict = [&scorer](const task::Blob& object, const task::Blob& hole) {
    return scorer.MatchCorrect(object.centroid_W, hole.centroid_W) ? vision::MatchVerdict::kRight
                                                                   : vision::MatchVerdict::kWrong;
  };
  auto attempt_t0 = Clock::now();
  scorer.wall_of_attempt = [&] {
    const double w = SecondsSince(attempt_t0);
    attempt_t0 = Clock::now();
    return w;
  };
  Observers observers(pictures, scorer);
  Rng task_rng = it.Derive("task");
  task.Run(task_rng, &observers);
  try {  // the attempts are scored: a picture that cannot be made does not break the iteration
    pictures.SavePlacedBox(*impl_->renderer, CellWithoutRobot(cell.world()));
  } catch (const std::exception& e) {
    KITTWIN_LOG(kWarn, "iteration " << iteration << ": no placed-box picture: " << e.what());
  }
  if (impl_->options.done) impl_->options.done();

  IterationOutcome out;
  out.sim_s = cell.world().time_s();
  const double wall = SecondsSince(t_start);
  out.timing_s = {{"render", times.render},
                  {"vision", times.vision},
                  {"planning", times.planning},
                  {"physics", std::max(0.0, wall - times.render - times.vision - times.planning)}};
  out.pictures = pictures.written();
  out.disturbed = scorer.Disturbed();
  return out;
}

}  // namespace kittwin::bench
