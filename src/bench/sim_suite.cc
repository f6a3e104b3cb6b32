#include "bench/sim_suite.h"

#include "bench/cell_from_scene.h"
#include "bench/sim_runner.h"

namespace kittwin::bench {

std::vector<std::string> SuiteFamilies() {
  std::vector<std::string> f = {"mixed"};
  for (const auto& name : PartFamilies()) f.push_back(name);
  return f;
}

SimSetRunner::SimSetRunner(const scene::Scene& scene) : limits_(LimitsFromScene(scene)) {}

void SimSetRunner::Generate(const SuiteInfo& info, uint64_t seed,
                            const std::filesystem::path& parts_file) {
  WritePartSetFile(GeneratePartSet({info.family, info.count, seed}, limits_), parts_file);
}

int SimSetRunner::Run(const SuiteInfo& info, uint64_t seed, const std::filesystem::path& parts_file,
                      BenchOptions run) {
  scene::LoadOptions lo;
  lo.part_set = parts_file;
  scene::Scene s = scene::LoadScene(info.scene, lo);
  ApplyOverrides(s, info.overrides);
  run.info = RunInfoForScene(s, info.scene, seed, info.strategy, info.iterations);
  SimRunnerOptions ro;
  ro.strategy = info.strategy;
  ro.seed = seed;
  SimIterationRunner runner(s, ro);
  return RunBench(run, &runner);
}

}  // namespace kittwin::bench
