// The command-line options of `kittwin bench` and `kittwin merge`, shared by src/app and by the
// test program that drives the machinery with synthetic iterations. Bad values throw InputError.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench/runner.h"

namespace kittwin::bench {

struct BenchCli {
  std::string scene;
  std::string parts;                 // another part set than the scene's (--parts FILE)
  std::optional<int> iterations;     // default: the scene's
  std::optional<uint64_t> seed;      // default: the scene's
  std::string strategy = "paper";
  int jobs = 1;
  std::string shard = "0/1";
  bool resume = false;
  std::string out;
  std::string progress = "auto";
  int pictures = 1;
  std::vector<std::string> set;      // strategy/vision/planning overrides "section.key=value"
  std::string calibration;           // a `kittwin calibrate` file the task uses (empty: none)
};

/// A seed as given on the command line: a non-negative decimal integer below 2^64, as the scene
/// file's `seed:` key; InputError naming the option and value otherwise (never wrapped).
uint64_t ParseSeed(const std::string& text);

/// Adds bench's options to `app`, storing into `cli`.
void AddBenchOptions(CLI::App& app, BenchCli& cli, const std::vector<std::string>& strategies);

/// Builds the options from parsed values and the run's description (scene, parts, defaults
/// resolved by the caller). Fills worker_args so that workers re-run the same command.
BenchOptions MakeBenchOptions(const BenchCli& cli, const RunInfo& info,
                              const std::string& command = "bench");

}  // namespace kittwin::bench
