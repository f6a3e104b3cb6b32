// The kittwin command: a thin shell that wires the libraries together. Exceptions are caught
// here only: bad input exits 2 with its message, any other failure exits 1.
#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <memory>

#include "app/command.h"
#include "common/error.h"
#include "common/log.h"
#include "vision/pipeline.h"

namespace kittwin::app {
std::vector<CommandEntry>& CommandRegistry() {
  static std::vector<CommandEntry> registry;
  return registry;
}

std::shared_ptr<vision::FrameDump> VisionFrameDumpFromEnvironment() {
  const char* dir = std::getenv("KITTWIN_VISION_DUMP_DIR");
  return dir && *dir ? std::make_shared<vision::FrameDump>(dir) : nullptr;
}
}  // namespace kittwin::app

int main(int argc, char** argv) {
  // llvmpipe and the image-sized buffers page-fault every frame when glibc trims the heap or
  // maps large blocks afresh (setting the trim threshold also fixes the mmap threshold at its
  // 128 KiB default): keep both high (docs/performance.md, Camera).
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  using namespace kittwin;
  CLI::App cli{"kittwin: a digital twin of a vision-based robotic kitting cell"};
  cli.require_subcommand(1);
  cli.set_version_flag("--version", "kittwin 0.1");
  int verbose = 0;
  cli.add_flag("-v,--verbose", verbose, "Log progress to stderr (-vv: and every grasp and preshape)");

  auto& registry = app::CommandRegistry();
  std::sort(registry.begin(), registry.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  std::map<CLI::App*, app::RunFn> runs;
  for (auto& entry : registry) {
    CLI::App* sub = cli.add_subcommand(entry.name, entry.description);
    runs[sub] = entry.setup(*sub);
  }
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    cli.exit(e);
    return 2;
  }
  if (verbose > 0) SetLogLevel(verbose > 1 ? LogLevel::kDebug : LogLevel::kInfo);
  try {
    for (auto& [sub, run] : runs) {
      if (sub->parsed()) return run();
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "kittwin: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kittwin: failed: %s\n", e.what());
    return 1;
  }
  return 1;
}
