#include "bench/suite_runner.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>

#include "bench/suite_files.h"
#include "common/error.h"
#include "common/file_io.h"

namespace kittwin::bench {

namespace fs = std::filesystem;

void CheckSuiteInfo(const SuiteInfo& info, const fs::path& out_dir,
                    const std::vector<std::string>& families, int max_count) {
  auto bad = [](const std::string& option, const std::string& value, const std::string& why) {
    return InputError("option --" + option + ": value " + value + " " + why);
  };
  if (out_dir.empty()) throw InputError("option --out: a directory is required");
  if (info.sets < 1) throw bad("sets", std::to_string(info.sets), "must be at least 1");
  if (info.set_seed > UINT64_MAX - static_cast<uint64_t>(info.sets - 1)) {
    throw bad("set-seed", std::to_string(info.set_seed),
              "with " + std::to_string(info.sets) + " sets passes 2^64 - 1");
  }
  if (info.count < 1 || info.count > max_count) {
    throw bad("count", std::to_string(info.count),
              "must be in [1, " + std::to_string(max_count) + "]");
  }
  if (std::find(families.begin(), families.end(), info.family) == families.end()) {
    std::string known;
    for (const auto& f : families) known += (known.empty() ? "" : ", ") + f;
    throw bad("family", "'" + info.family + "'", "is not a family (" + known + ")");
  }
  if (info.iterations < 1) {
    throw bad("iterations", std::to_string(info.iterations), "must be at least 1");
  }
}

namespace {

// Refuses an --out that holds a bench run, another suite, or this one without --resume.
void PrepareOut(const SuiteOptions& o) {
  EnsureDirectory(o.out_dir);
  std::error_code ec;
  if (fs::exists(o.out_dir / "run.json", ec)) {
    throw InputError("option --out: " + o.out_dir.string() +
                     " holds a bench run; choose another --out");
  }
  if (!fs::exists(o.out_dir / "suite-run.json", ec)) return;
  if (!o.resume) {
    throw InputError("option --out: " + o.out_dir.string() +
                     " holds a suite already; pass --resume to continue it, or choose another --out");
  }
  if (const std::string d = ReadSuiteInfo(o.out_dir).Difference(o.info); !d.empty()) {
    throw InputError(o.out_dir.string() + "/suite-run.json: --resume of a different suite: " + d);
  }
}

BenchOptions SetBenchOptions(const SuiteOptions& o, uint64_t seed) {
  BenchOptions b;
  b.out_dir = SetRunDir(o.out_dir, seed);
  b.jobs = o.jobs;
  b.resume = fs::exists(b.out_dir / "run.json");  // a cut set goes on
  b.progress = o.progress;
  b.picture_iterations = o.pictures;
  b.self_exe = o.self_exe;
  b.worker_args = {"bench",        "--scene",  o.info.scene,
                   "--parts",      SetPartsFile(o.out_dir, seed).string(),
                   "--iterations", std::to_string(o.info.iterations),
                   "--seed",       std::to_string(seed),
                   "--strategy",   o.info.strategy};
  for (const auto& s : o.info.overrides) {
    b.worker_args.push_back("--set");
    b.worker_args.push_back(s);
  }
  return b;
}

int RunSet(const SuiteOptions& o, SetRunner& runner, int i) {
  const uint64_t seed = o.info.SeedOf(i);
  if (o.resume && SetFinished(o.out_dir, seed)) {
    std::printf("kittwin suite: set %llu finished already (kept)\n",
                static_cast<unsigned long long>(seed));
    return 0;
  }
  const fs::path parts = SetPartsFile(o.out_dir, seed);
  std::error_code ec;
  if (!o.resume || !fs::exists(parts, ec)) runner.Generate(o.info, seed, parts);
  return runner.Run(o.info, seed, parts, SetBenchOptions(o, seed));
}

// The worse of two exit codes: interrupted, then a failure, then broken iterations.
int Worse(int a, int b) {
  for (int code : {kExitInterrupted, 1, kExitBroken}) {
    if (a == code || b == code) return code;
  }
  return std::max(a, b);
}

}  // namespace

int RunSuite(const SuiteOptions& o, SetRunner& runner) {
  PrepareOut(o);
  WriteSuiteRun(o.out_dir, o.info, o.shard);
  int rc = 0, run = 0;
  for (int i = 0; i < o.info.sets && rc != kExitInterrupted; ++i) {
    if (!o.shard.Contains(i)) continue;
    std::fprintf(stderr, "kittwin suite: set %d of %d (set seed %llu)\n", i + 1, o.info.sets,
                 static_cast<unsigned long long>(o.info.SeedOf(i)));
    rc = Worse(rc, RunSet(o, runner, i));
    ++run;
  }
  if (rc == kExitInterrupted) {
    std::printf("kittwin suite: interrupted; continue with the same command and --resume\n");
    return rc;
  }
  const std::vector<SuiteSet> sets = ReadFinishedSets(o.out_dir, o.info, o.shard);
  WriteSuiteReport(o.out_dir, o.info, sets);
  std::printf("kittwin suite: %s/suite.md (suite.json): %zu of %d sets of shard %s finished\n",
              o.out_dir.c_str(), sets.size(), run, o.shard.ToString().c_str());
  return rc;
}

}  // namespace kittwin::bench
