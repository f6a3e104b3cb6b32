#include "bench/bench_cli.h"

#include <cerrno>
#include <cstdlib>

#include "common/error.h"

namespace kittwin::bench {

uint64_t ParseSeed(const std::string& text) {
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = digits ? std::strtoull(text.c_str(), &end, 10) : 0;
  if (!digits || errno != 0 || *end != '\0') {
    throw InputError("option --seed: value '" + text +
                     "' is not a non-negative integer below 2^64 (18446744073709551616)");
  }
  return static_cast<uint64_t>(v);
}

void AddBenchOptions(CLI::App& app, BenchCli& cli, const std::vector<std::string>& strategies) {
  app.add_option("--scene", cli.scene, "Scene file (YAML)")->required();
  app.add_option("--parts", cli.parts,
                 "Part-set file to run the cell with instead of the scene's (the box is made for it)");
  app.add_option("--iterations", cli.iterations, "Iterations (default: the scene's, else 50)");
  app.add_option("--seed", cli.seed, "Seed of the run (default: the scene's)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            try {
              ParseSeed(text);
            } catch (const InputError& e) {
              return e.what();
            }
            return "";
          },
          "UINT64"));
  app.add_option("--strategy", cli.strategy, "Kitting strategy")
      ->check(CLI::IsMember(strategies));
  app.add_option("--jobs", cli.jobs, "Worker processes (results do not depend on it)")
      ->check(CLI::Range(1, 256));
  app.add_option("--shard", cli.shard, "Run only iterations i with i % N == K (K/N, 0-based)");
  app.add_flag("--resume", cli.resume, "Continue the run in --out: skip complete iterations");
  app.add_option("--out", cli.out, "Result directory")->required();
  app.add_option("--progress", cli.progress, "Progress display")
      ->check(CLI::IsMember({"auto", "bar", "lines", "quiet"}));
  app.add_option("--pictures", cli.pictures, "Save pictures of the first N iterations")
      ->check(CLI::Range(0, 1000000));
  app.add_option("--set", cli.set, "Override a scene parameter: section.key=value (repeatable)");
  app.add_option("--calibration", cli.calibration,
                 "Calibration file (kittwin calibrate) the task uses instead of the scene's "
                 "camera.calibration_file or nominal camera");
}

BenchOptions MakeBenchOptions(const BenchCli& cli, const RunInfo& info, const std::string& command) {
  BenchOptions o;
  o.info = info;
  o.out_dir = cli.out;
  o.jobs = cli.jobs;
  o.shard = ParseShard(cli.shard);
  o.resume = cli.resume;
  o.picture_iterations = cli.pictures;
  if (cli.progress == "bar") o.progress = ProgressMode::kBar;
  else if (cli.progress == "lines") o.progress = ProgressMode::kLines;
  else if (cli.progress == "quiet") o.progress = ProgressMode::kQuiet;
  else o.progress = ProgressMode::kAuto;
  o.worker_args = {command,        "--scene",      info.scene,
                   "--iterations", std::to_string(info.iterations),
                   "--seed",       std::to_string(info.seed),
                   "--strategy",   info.strategy};
  if (!cli.parts.empty()) {
    o.worker_args.push_back("--parts");
    o.worker_args.push_back(cli.parts);
  }
  for (const auto& s : cli.set) {
    o.worker_args.push_back("--set");
    o.worker_args.push_back(s);
  }
  if (!cli.calibration.empty()) {
    o.worker_args.push_back("--calibration");
    o.worker_args.push_back(cli.calibration);
  }
  return o;
}

}  // namespace kittwin::bench
