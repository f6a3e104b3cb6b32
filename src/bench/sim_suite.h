// The twin's SetRunner for `kittwin suite` (bench/suite_runner.h): a set's parts drawn by
// GeneratePartSet within the limits of the scene's cell, and its run the scene loaded again with
// that parts file (scene::LoadOptions::part_set: the box generated for them; as `kittwin bench
// --parts` loads it, so that workers agree on the run) with the suite's --set overrides.
#pragma once

#include <string>
#include <vector>

#include "bench/part_generator.h"
#include "bench/suite_runner.h"
#include "scene/scene.h"

namespace kittwin::bench {

/// "mixed" and every PartFamilies() name: what --family takes.
std::vector<std::string> SuiteFamilies();

class SimSetRunner : public SetRunner {
 public:
  /// `scene`: the suite's scene with its overrides applied (the generator's limits come from it).
  explicit SimSetRunner(const scene::Scene& scene);
  void Generate(const SuiteInfo& info, uint64_t seed,
                const std::filesystem::path& parts_file) override;
  int Run(const SuiteInfo& info, uint64_t seed, const std::filesystem::path& parts_file,
          BenchOptions run) override;

 private:
  PartLimits limits_;
};

}  // namespace kittwin::bench
