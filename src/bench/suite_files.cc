#include "bench/suite_files.h"

#include <cstdio>

#include "common/error.h"
#include "common/file_io.h"
#include "scene/parts.h"

namespace kittwin::bench {

namespace fs = std::filesystem;

void WriteSuiteRun(const fs::path& dir, const SuiteInfo& info, const Shard& shard) {
  nlohmann::ordered_json j = info.ToJson();
  j["shard"] = shard.ToString();
  WriteFileAtomic(dir / "suite-run.json", j.dump(2) + "\n");
}

namespace {

nlohmann::json ReadSuiteRunJson(const fs::path& dir) {
  const fs::path p = dir / "suite-run.json";
  std::error_code ec;
  if (!fs::exists(p, ec)) throw InputError(p.string() + ": not found (not a suite directory)");
  nlohmann::json j = nlohmann::json::parse(ReadTextFile(p), nullptr, false);
  if (j.is_discarded()) throw InputError(p.string() + ": not valid JSON");
  return j;
}

}  // namespace

SuiteInfo ReadSuiteInfo(const fs::path& dir) {
  return SuiteInfo::FromJson(ReadSuiteRunJson(dir), (dir / "suite-run.json").string());
}

Shard ReadSuiteShard(const fs::path& dir) {
  const nlohmann::json j = ReadSuiteRunJson(dir);
  if (!j.contains("shard") || !j["shard"].is_string()) {
    throw InputError((dir / "suite-run.json").string() + ": key 'shard' missing");
  }
  return ParseShard(j["shard"].get<std::string>());
}

fs::path SetPartsFile(const fs::path& dir, uint64_t seed) {
  return dir / "sets" / (SetDirName(seed) + ".yaml");
}

fs::path SetRunDir(const fs::path& dir, uint64_t seed) { return dir / SetDirName(seed); }

bool SetFinished(const fs::path& dir, uint64_t seed) {
  std::error_code ec;
  return fs::exists(SetRunDir(dir, seed) / "summary.json", ec) &&
         fs::exists(SetPartsFile(dir, seed), ec);
}

std::vector<PartFeatures> PartSetFeatures(const fs::path& parts_file) {
  std::vector<PartShape> shapes;
  for (const scene::PartSpec& p : scene::LoadPartSet(parts_file)) {
    shapes.push_back({p.name, p.family, p.footprint, p.height_m});
  }
  return SetFeatures(shapes);
}

std::vector<SuiteSet> ReadFinishedSets(const fs::path& dir, const SuiteInfo& info,
                                       const Shard& shard) {
  std::vector<SuiteSet> sets;
  for (int i = 0; i < info.sets; ++i) {
    const uint64_t seed = info.SeedOf(i);
    if (!shard.Contains(i) || !SetFinished(dir, seed)) continue;
    SuiteSet s;
    s.seed = seed;
    s.parts = PartSetFeatures(SetPartsFile(dir, seed));
    // The run must be of the parts file's parts, in its order (the log's part indices).
    std::vector<std::string> names;
    for (const auto& p : s.parts) names.push_back(p.name);
    if (ReadRunInfo(SetRunDir(dir, seed)).part_names != names) {
      throw InputError(SetRunDir(dir, seed).string() + "/run.json: its parts are not those of " +
                       SetPartsFile(dir, seed).string());
    }
    s.log = ReadRunLog(SetRunDir(dir, seed) / "attempts.jsonl");
    sets.push_back(std::move(s));
  }
  return sets;
}

namespace {

// Copies set `seed`'s parts file and run directory from `from` into `to` (nothing when the same).
void CopySet(const fs::path& from, const fs::path& to, uint64_t seed) {
  std::error_code ec;
  if (fs::equivalent(from, to, ec)) return;
  EnsureDirectory(to / "sets");
  fs::copy_file(SetPartsFile(from, seed), SetPartsFile(to, seed),
                fs::copy_options::overwrite_existing);
  fs::remove_all(SetRunDir(to, seed));
  fs::copy(SetRunDir(from, seed), SetRunDir(to, seed), fs::copy_options::recursive);
}

}  // namespace

int MergeSuites(const std::vector<fs::path>& dirs, const fs::path& out) {
  if (dirs.empty()) throw InputError("kittwin suite --merge: give at least one suite directory");
  const SuiteInfo info = ReadSuiteInfo(dirs[0]);
  std::error_code ec;
  if (fs::exists(out / "suite-run.json", ec)) {
    if (const std::string d = ReadSuiteInfo(out).Difference(info); !d.empty()) {
      throw InputError("option --out: " + out.string() + " holds a different suite (" + d + ")");
    }
  } else if (fs::exists(out / "run.json", ec)) {
    throw InputError("option --out: " + out.string() + " holds a bench run, not a suite");
  }
  std::vector<int> owner(info.sets, -1);
  for (size_t k = 0; k < dirs.size(); ++k) {
    if (const std::string d = info.Difference(ReadSuiteInfo(dirs[k])); !d.empty()) {
      throw InputError(dirs[k].string() + ": not a shard of the same suite as " +
                       dirs[0].string() + ": " + d);
    }
    for (int i = 0; i < info.sets; ++i) {
      if (!SetFinished(dirs[k], info.SeedOf(i))) continue;
      if (owner[i] >= 0) {
        throw InputError(dirs[k].string() + ": set " + std::to_string(info.SeedOf(i)) +
                         " is also in " + dirs[owner[i]].string() + " (overlapping shards)");
      }
      owner[i] = static_cast<int>(k);
    }
  }
  EnsureDirectory(out);
  int missing = 0;
  for (int i = 0; i < info.sets; ++i) {
    if (owner[i] < 0) ++missing;
    else CopySet(dirs[owner[i]], out, info.SeedOf(i));
  }
  WriteSuiteRun(out, info, Shard{});
  WriteSuiteReport(out, info, ReadFinishedSets(out, info, Shard{}));
  std::printf("kittwin suite: merged %zu directories into %s/suite.md: %d of %d sets present\n",
              dirs.size(), out.c_str(), info.sets - missing, info.sets);
  if (missing > 0) {
    std::fprintf(stderr, "kittwin suite: %d of %d sets missing: a shard is incomplete (resume it)\n",
                 missing, info.sets);
    return kExitIncomplete;
  }
  return 0;
}

}  // namespace kittwin::bench
