// The report of a suite of generated part sets (kittwin suite): DIR/suite.json (deterministic:
// the same sets give the same bytes, however they were sharded) and DIR/suite.md, plus
// DIR/plots/rate_by_family.svg. Rates count every attempt (planner failures and broken ones are
// failures), with Wilson 95 % intervals: overall, per family, per bin of each part feature
// (bench/part_features.h), failure causes per family, and the worst sets with their pictures.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/part_features.h"
#include "bench/results_log.h"

namespace kittwin::bench {

/// What a suite was asked to do; DIR/suite-run.json holds it with the shard.
struct SuiteInfo {
  std::string scene;  // the scene file as given
  std::string family = "mixed";
  int count = 7;      // parts per set
  int sets = 0;
  uint64_t set_seed = 0;
  int iterations = 1;
  std::string strategy = "paper";
  std::vector<std::string> overrides;  // --set section.key=value, in order

  uint64_t SeedOf(int set) const { return set_seed + static_cast<uint64_t>(set); }
  nlohmann::ordered_json ToJson() const;
  static SuiteInfo FromJson(const nlohmann::json& j, const std::string& where);
  /// Empty if equal, else the first differing field named.
  std::string Difference(const SuiteInfo& other) const;
};

/// One finished set: its parts (scene order, as the log's part indices) and its complete log.
struct SuiteSet {
  uint64_t seed = 0;
  std::vector<PartFeatures> parts;
  RunLog log;
};

/// "set-<seed>": a set's run directory (and sets/set-<seed>.yaml its parts file) in DIR.
std::string SetDirName(uint64_t seed);

/// Bin labels of a feature value: edges e0 < e1 < ... give "< e0", "e0-e1", ..., ">= en" (with
/// `unit`); EdgeBin is the label `value` falls in.
std::vector<std::string> EdgeBinLabels(const std::vector<double>& edges, const std::string& unit);
std::string EdgeBin(double value, const std::vector<double>& edges, const std::string& unit);

/// suite.json's content; sets in any order (they are sorted by seed).
nlohmann::ordered_json SuiteSummary(const SuiteInfo& info, std::vector<SuiteSet> sets);

/// suite.md's text from the summary.
std::string SuiteMarkdown(const nlohmann::ordered_json& summary);

/// Writes suite.json, suite.md and plots/rate_by_family.svg into `dir` (atomically).
void WriteSuiteReport(const std::filesystem::path& dir, const SuiteInfo& info,
                      const std::vector<SuiteSet>& sets);

}  // namespace kittwin::bench
