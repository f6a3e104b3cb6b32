// Subcommand registry of the `kittwin` program. Each src/app/cmd_<name>.cc registers itself with
// KITTWIN_COMMAND(name, setup): setup adds the subcommand's options to a CLI11 App and returns
// the function that runs it. Exit codes: 0 success, 1 failure, 2 bad input (InputError).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace kittwin::vision {
class FrameDump;
}

namespace kittwin::app {

using RunFn = std::function<int()>;
using SetupFn = std::function<RunFn(CLI::App&)>;

struct CommandEntry {
  std::string name;
  std::string description;
  SetupFn setup;
};

std::vector<CommandEntry>& CommandRegistry();

/// KITTWIN_VISION_DUMP_DIR=DIR: a dump that keeps every frame the vision sees and every ICP it
/// draws in DIR; null when the variable is unset or empty. A command that runs the vision asks
/// once and hands the dump to its pipelines (vision reads no environment).
std::shared_ptr<vision::FrameDump> VisionFrameDumpFromEnvironment();

struct CommandRegistrar {
  CommandRegistrar(std::string name, std::string description, SetupFn setup) {
    CommandRegistry().push_back({std::move(name), std::move(description), std::move(setup)});
  }
};

}  // namespace kittwin::app

#define KITTWIN_COMMAND(ident, name, description, setup) \
  static ::kittwin::app::CommandRegistrar kittwin_command_##ident(name, description, setup)
