// TEST ONLY: a stand-in for the kittwin program with the same `bench`, `merge` and `suite` command
// lines (suite: --scene, --sets, --set-seed, --iterations, --shard, --out, --progress, --resume,
// --merge), whose iterations are SyntheticRunner's and sets SyntheticSetRunner's. Lets the tests run the real worker, shard, resume and
// GNU parallel paths in seconds. Its output is never a result.
#include <cstdio>
#include <fstream>

#include "bench/bench_cli.h"
#include "common/error.h"
#include "synthetic_runner.h"
#include "synthetic_suite.h"
#include "bench/suite_files.h"

int main(int argc, char** argv) {
  using namespace kittwin;
  CLI::App app{"fake kittwin (synthetic benchmark iterations, tests only)"};
  app.require_subcommand(1);
  bench::BenchCli cli;
  CLI::App* b = app.add_subcommand("bench", "synthetic benchmark");
  bench::AddBenchOptions(*b, cli, {"paper", "improved"});
  CLI::App* m = app.add_subcommand("merge", "merge shards");
  std::vector<std::string> dirs;
  std::string out;
  m->add_option("dirs", dirs)->required();
  m->add_option("--out", out)->required();
  bench::MergeOptions mo;
  m->add_flag("--force", mo.force);
  m->add_flag("--partial", mo.partial);
  CLI::App* s = app.add_subcommand("suite", "synthetic suite");
  bench::SuiteOptions so;
  std::string shard = "0/1", progress;
  std::vector<std::string> merge;
  s->add_option("--scene", so.info.scene);
  s->add_option("--sets", so.info.sets);
  s->add_option("--set-seed", so.info.set_seed);
  s->add_option("--iterations", so.info.iterations);
  s->add_option("--shard", shard);
  s->add_option("--out", so.out_dir)->required();
  s->add_option("--progress", progress);
  s->add_flag("--resume", so.resume);
  s->add_option("--merge", merge);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    if (s->parsed() && !merge.empty()) {
      return bench::MergeSuites({merge.begin(), merge.end()}, so.out_dir);
    }
    if (s->parsed()) {
      so.shard = bench::ParseShard(shard);
      so.progress = bench::ProgressMode::kQuiet;
      bench::testing::SyntheticSetRunner runner;
      return bench::RunSuite(so, runner);
    }
    if (m->parsed()) {
      std::vector<std::filesystem::path> p(dirs.begin(), dirs.end());
      return bench::MergeRuns(p, out, mo);
    }
    bench::RunInfo info;
    info.scene = cli.scene;
    info.scene_name = "synthetic";
    info.seed = cli.seed.value_or(7);
    info.strategy = cli.strategy;
    info.iterations = cli.iterations.value_or(50);
    info.part_names = bench::testing::SyntheticParts();
    bench::BenchOptions o = bench::MakeBenchOptions(cli, info);
    bench::testing::SyntheticRunner runner(info.seed);
    return bench::RunBench(o, &runner);
  } catch (const InputError& e) {
    std::fprintf(stderr, "kittwin: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kittwin: failed: %s\n", e.what());
    return 1;
  }
}
