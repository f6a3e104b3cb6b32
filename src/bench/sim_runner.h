// One benchmark iteration in the twin: a fresh SimCell from the scene and the layout of iteration
// i (scene::SampleLayout with Rng::ForIteration(seed, i).Derive("layout"), as `kittwin render
// --seed` uses), the kitting task on the simulated hardware with the real vision and planner,
// and every attempt scored against the physics world's truth as soon as it ends. Wall time is
// split by stage (physics, render, vision, planning) for timing.json.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "bench/runner.h"
#include "hw/arm.h"
#include "scene/scene.h"

namespace kittwin::vision {
class FrameDump;
}

namespace kittwin::bench {

struct SimRunnerOptions {
  std::string strategy = "paper";
  uint64_t seed = 0;
  bool keep_every_picture = false;  // kittwin run: every frame of every step
  double outside_fps = 0;           // > 0: render an outside view this often (sim time) into
                                    // <pictures>/outside/%05d.png (kittwin run's video)
  /// Optional: wraps the simulated arm (kittwin run --dry-run: URScript of every motion); called
  /// once per iteration, its result is what the task drives. `done` is called after the task.
  std::function<hw::Arm*(hw::Arm& sim_arm)> wrap_arm;
  std::function<void()> done;
  /// Optional: the arm's joints at the start (kittwin run --dry-run: hardware.start_joints),
  /// instead of the twin's home configuration.
  std::optional<robot::JointVector> start_q;
  /// Optional: where the task's vision leaves every frame it sees and every ICP (null: nowhere).
  std::shared_ptr<vision::FrameDump> frame_dump;
};

class SimIterationRunner : public IterationRunner {
 public:
  /// `scene` is copied. Throws InputError for bad strategy/vision/planning parameters (checked
  /// once here so that a bad scene fails before the first iteration).
  SimIterationRunner(const scene::Scene& scene, const SimRunnerOptions& options);
  ~SimIterationRunner() override;

  IterationOutcome Run(int iteration, const std::filesystem::path& run_dir,
                       const std::filesystem::path& picture_dir, AttemptSink& sink) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The RunInfo of a scene (name, parts) for a run with `seed`, `strategy`, `iterations`.
RunInfo RunInfoForScene(const scene::Scene& scene, const std::string& scene_arg, uint64_t seed,
                        const std::string& strategy, int iterations);

}  // namespace kittwin::bench
