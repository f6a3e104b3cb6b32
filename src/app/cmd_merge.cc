// `kittwin merge DIR... --out DIR [--force] [--partial]`: joins shard directories of one
// benchmark run (kittwin bench --shard K/N) into the files a single run gives. Shards of
// different runs, or an --out holding another run without --force: exit code 2. Missing
// iterations: exit code 4 unless --partial; broken ones: 3 (docs/benchmark.md).
#include <cstdio>
#include <memory>

#include "app/command.h"
#include "bench/runner.h"

namespace kittwin::app {
namespace {

RunFn SetupMerge(CLI::App& app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto opts = std::make_shared<bench::MergeOptions>();
  app.add_option("dirs", *dirs, "Shard result directories")->required();
  app.add_option("--out", *out, "Merged result directory")->required();
  app.add_flag("--force", opts->force, "Overwrite an --out that holds a different run");
  app.add_flag("--partial", opts->partial, "Accept shards that lack some iterations (exit 0)");
  return [dirs, out, opts]() -> int {
    std::vector<std::filesystem::path> paths(dirs->begin(), dirs->end());
    return bench::MergeRuns(paths, *out, *opts);
  };
}

}  // namespace

KITTWIN_COMMAND(merge, "merge", "Merge benchmark shards into one result directory", SetupMerge);

}  // namespace kittwin::app
