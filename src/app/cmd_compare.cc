// `kittwin compare A B`: two result directories side by side with Wilson 95% intervals (see
// bench/compare.h), printed as Markdown; --out FILE also writes it. Exit 2 for a directory
// without a readable summary.json.
#include <cstdio>
#include <memory>

#include "app/command.h"
#include "bench/compare.h"
#include "common/file_io.h"

namespace kittwin::app {
namespace {

struct CompareCli {
  std::string a, b, out;
};

RunFn SetupCompare(CLI::App& app) {
  auto cli = std::make_shared<CompareCli>();
  app.add_option("A", cli->a, "First result directory")->required();
  app.add_option("B", cli->b, "Second result directory")->required();
  app.add_option("--out", cli->out, "Also write the comparison to this file");
  return [cli]() -> int {
    const std::string md = bench::CompareRuns(cli->a, cli->b);
    std::fputs(md.c_str(), stdout);
    if (!cli->out.empty()) WriteFileAtomic(cli->out, md);
    return 0;
  };
}

}  // namespace

KITTWIN_COMMAND(compare, "compare", "Two result directories side by side, with intervals",
                SetupCompare);

}  // namespace kittwin::app
