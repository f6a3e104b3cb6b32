// TEST ONLY: a SetRunner whose sets are seven rectangles of two families (their sizes drawn from
// the set seed) run by SyntheticRunner, for the suite's shard, resume and GNU parallel paths.
#pragma once

#include <fstream>

#include "bench/suite_runner.h"
#include "common/file_io.h"
#include "common/rng.h"
#include "synthetic_runner.h"

namespace kittwin::bench::testing {

class SyntheticSetRunner : public SetRunner {
 public:
  void Generate(const SuiteInfo& info, uint64_t seed, const std::filesystem::path& file) override {
    Rng rng = Rng::ForIteration(seed, 0).Derive("synthetic_parts");
    std::string text = "parts:\n";
    for (const std::string& name : SyntheticParts()) {
      const int w = static_cast<int>(rng.UniformInt(30, 100)), h = static_cast<int>(rng.UniformInt(20, 40));
      text += "  - name: " + name + "\n    family: " + (w > 60 ? "long" : "short") +
              "\n    height_mm: 20\n    mass_g: 20\n    friction: 0.5\n"
              "    rotationally_symmetric: false\n    outline_mm: [[0, 0], [" + std::to_string(w) +
              ", 0], [" + std::to_string(w) + ", " + std::to_string(h) + "], [0, " +
              std::to_string(h) + "]]\n";
    }
    (void)info;
    EnsureDirectory(file.parent_path());
    WriteFileAtomic(file, text);
  }
  int Run(const SuiteInfo& info, uint64_t seed, const std::filesystem::path&,
          BenchOptions run) override {
    run.info.scene = info.scene;
    run.info.scene_name = "synthetic";
    run.info.seed = seed;
    run.info.strategy = info.strategy;
    run.info.iterations = info.iterations;
    run.info.part_names = SyntheticParts();
    SyntheticRunner runner(seed);
    return RunBench(run, &runner);
  }
};

}  // namespace kittwin::bench::testing
