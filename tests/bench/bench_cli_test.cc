#include "bench/bench_cli.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace kittwin::bench {
namespace {

TEST(BenchCli, ParsesAndBuildsWorkerArguments) {
  CLI::App app;
  BenchCli cli;
  AddBenchOptions(app, cli, {"paper", "improved"});
  app.parse("--scene s.yaml --out d --jobs 2 --shard 1/3 --strategy improved --set strategy.x=1",
            false);
  RunInfo info;
  info.scene = "s.yaml";
  info.seed = 9;
  info.iterations = 12;
  info.strategy = cli.strategy;
  const BenchOptions o = MakeBenchOptions(cli, info);
  EXPECT_EQ(o.jobs, 2);
  EXPECT_EQ(o.shard.index, 1);
  EXPECT_EQ(o.shard.count, 3);
  const std::vector<std::string> want = {"bench", "--scene", "s.yaml", "--iterations", "12",
                                         "--seed", "9", "--strategy", "improved", "--set",
                                         "strategy.x=1"};
  EXPECT_EQ(o.worker_args, want);
}

TEST(BenchCli, WorkersGetTheSamePartSet) {
  CLI::App app;
  BenchCli cli;
  AddBenchOptions(app, cli, {"paper", "improved"});
  app.parse("--scene s.yaml --parts gen/p.yaml --out d --jobs 2", false);
  RunInfo info;
  info.scene = "s.yaml";
  info.iterations = 2;
  info.strategy = cli.strategy;
  const std::vector<std::string> want = {"bench",    "--scene", "s.yaml",  "--iterations",
                                         "2",        "--seed",  "0",       "--strategy",
                                         "paper",    "--parts", "gen/p.yaml"};
  EXPECT_EQ(MakeBenchOptions(cli, info).worker_args, want);
}

TEST(BenchCli, RejectsBadValues) {
  CLI::App app;
  BenchCli cli;
  AddBenchOptions(app, cli, {"paper"});
  EXPECT_THROW(app.parse("--scene s --out d --strategy nope", false), CLI::ParseError);
  CLI::App app2;
  BenchCli cli2;
  AddBenchOptions(app2, cli2, {"paper"});
  EXPECT_THROW(app2.parse("--scene s --out d --jobs 0", false), CLI::ParseError);
  for (const char* bad : {"3/3", "1", "a/b", "-1/2", "1/0", "1/2x"}) {
    EXPECT_THROW(ParseShard(bad), InputError) << bad;
  }
  EXPECT_EQ(ParseShard("2/5").ToString(), "2/5");
}

}  // namespace
}  // namespace kittwin::bench
