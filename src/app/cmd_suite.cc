// `kittwin suite`: the benchmark over many generated part sets (docs/benchmark.md, Suites of
// generated sets). Runs the sets of a shard into --out and writes suite.json and suite.md;
// `kittwin suite --merge DIR... --out DIR` joins the directories of a suite's shards. Bad
// arguments: a message naming the option and value, exit code 2; 3, 4 and 130 as kittwin bench's.
#include <cstdio>
#include <memory>

#include "app/command.h"
#include "bench/bench_cli.h"
#include "common/error.h"

#ifdef KITTWIN_HAVE_SUITE
#include "bench/cell_from_scene.h"
#include "bench/scene_check.h"
#include "bench/suite_files.h"
#include "bench/sim_suite.h"
#include "scene/scene.h"
#endif

namespace kittwin::app {
namespace {

struct SuiteCli {
  bench::BenchCli bench;  // scene, iterations, strategy, jobs, shard, resume, out, progress, set
  int sets = 0;
  std::string set_seed;
  std::string family = "mixed";
  int count = 7;
  std::vector<std::string> merge;
};

void AddSuiteOptions(CLI::App& app, SuiteCli& c) {
  app.add_option("--scene", c.bench.scene, "Scene file (YAML): the cell the sets run in");
  app.add_option("--sets", c.sets, "Number of generated part sets");
  app.add_option("--set-seed", c.set_seed, "Seed of the first set (set i has seed S + i)");
  app.add_option("--iterations", c.bench.iterations, "Iterations per set");
  app.add_option("--family", c.family, "Family of the generated parts, or mixed");
  app.add_option("--count", c.count, "Parts per set");
  app.add_option("--strategy", c.bench.strategy, "Kitting strategy")
      ->check(CLI::IsMember({"paper", "improved"}));
  app.add_option("--jobs", c.bench.jobs, "Worker processes of each set's run")
      ->check(CLI::Range(1, 256));
  app.add_option("--shard", c.bench.shard, "Run only sets i with i % N == K (K/N, 0-based)");
  app.add_flag("--resume", c.bench.resume, "Continue the suite in --out: skip finished sets");
  app.add_option("--out", c.bench.out, "Suite directory")->required();
  app.add_option("--progress", c.bench.progress, "Progress display")
      ->check(CLI::IsMember({"auto", "bar", "lines", "quiet"}));
  app.add_option("--pictures", c.bench.pictures, "Each set saves pictures of its first N iterations")
      ->check(CLI::Range(0, 1000000));
  app.add_option("--set", c.bench.set, "Override a scene parameter: section.key=value (repeatable)");
  app.add_option("--merge", c.merge, "Merge these suite shard directories into --out instead");
}

#ifdef KITTWIN_HAVE_SUITE
uint64_t ParseSetSeed(const std::string& text) {
  if (text.empty()) throw InputError("option --set-seed: required (the seed of the first set)");
  try {
    return bench::ParseSeed(text);
  } catch (const InputError&) {
    throw InputError("option --set-seed: value '" + text +
                     "' is not a non-negative integer below 2^64");
  }
}

int RunSuiteCommand(const SuiteCli& c) {
  if (!c.merge.empty()) {
    return bench::MergeSuites({c.merge.begin(), c.merge.end()}, c.bench.out);
  }
  if (c.bench.scene.empty()) throw InputError("option --scene: required");
  if (!c.bench.iterations) throw InputError("option --iterations: required");
  bench::SuiteOptions o;
  o.info.scene = c.bench.scene;
  o.info.family = c.family;
  o.info.count = c.count;
  o.info.sets = c.sets;
  o.info.set_seed = ParseSetSeed(c.set_seed);
  o.info.iterations = *c.bench.iterations;
  o.info.strategy = c.bench.strategy;
  o.info.overrides = c.bench.set;
  o.out_dir = c.bench.out;
  bench::CheckSuiteInfo(o.info, o.out_dir, bench::SuiteFamilies(), bench::kMaxGeneratedParts);
  const bench::BenchOptions b = bench::MakeBenchOptions(c.bench, {});
  o.jobs = b.jobs;
  o.shard = b.shard;
  o.resume = b.resume;
  o.progress = b.progress;
  o.pictures = b.picture_iterations;
  scene::Scene s = scene::LoadScene(c.bench.scene);
  bench::CheckOverridesAreRead(s, c.bench.strategy, c.bench.set);
  bench::ApplyOverrides(s, c.bench.set);
  bench::SimSetRunner runner(s);
  return bench::RunSuite(o, runner);
}
#endif

RunFn SetupSuite(CLI::App& app) {
  auto cli = std::make_shared<SuiteCli>();
  AddSuiteOptions(app, *cli);
  return [cli]() -> int {
#ifdef KITTWIN_HAVE_SUITE
    return RunSuiteCommand(*cli);
#else
    throw RuntimeFailure("kittwin suite: this build has no simulated cell (src/sim)");
#endif
  };
}

}  // namespace

KITTWIN_COMMAND(suite, "suite",
                "Benchmark over generated part sets: rates per family and part feature (--out DIR)",
                SetupSuite);

}  // namespace kittwin::app
