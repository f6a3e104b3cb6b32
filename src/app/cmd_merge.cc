// `kittwin merge DIR... --out DIR`: joins shard directories of one benchmark run (kittwin bench
// --shard K/N) into the files a single run gives. Shards of different runs: exit code 2.
#include <cstdio>
#include <memory>

#include "app/command.h"
#include "bench/runner.h"

namespace kittwin::app {
namespace {

RunFn SetupMerge(CLI::App& app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  app.add_option("dirs", *dirs, "Shard result directories")->required();
  app.add_option("--out", *out, "Merged result directory")->required();
  return [dirs, out]() -> int {
    std::vector<std::filesystem::path> paths(dirs->begin(), dirs->end());
    bench::MergeRuns(paths, *out);
    std::printf("kittwin merge: %zu directories into %s/report.md\n", paths.size(), out->c_str());
    return 0;
  };
}

}  // namespace

KITTWIN_COMMAND(merge, "merge", "Merge benchmark shards into one result directory", SetupMerge);

}  // namespace kittwin::app
