// The benchmark's counts and rates, computed from a sorted RunLog alone, in the paper's terms
// (section 4, Tables 1-3): matching over all attempts, overall success with planner failures left
// out, grasp+place over correct matches only. Deterministic: no wall-clock figure enters it.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/results_log.h"

namespace kittwin::bench {

/// What a run was asked to do; written to DIR/run.json and checked on --resume and merge.
struct RunInfo {
  std::string scene;       // the scene file as given
  std::string scene_name;
  uint64_t seed = 0;
  std::string strategy;
  int iterations = 0;      // requested (all shards together)
  std::vector<std::string> part_names;  // scene order
  std::string part_set;  // the part-set file the parts came from (--parts or the scene's; "" inline)

  nlohmann::ordered_json ToJson() const;
  static RunInfo FromJson(const nlohmann::json& j, const std::string& where);
  /// Empty if equal, else the first differing field named.
  std::string Difference(const RunInfo& other) const;
};

/// Wilson score interval for `success` out of `n` (z = 1.96 for 95%). n = 0 gives [0, 1].
struct Interval {
  double lo = 0, hi = 1;
};
Interval Wilson(int success, int n, double z = 1.959963984540054);

/// A rate as the results files write it: {success_key: success, "attempts", "rate", "wilson95"}.
nlohmann::ordered_json RateJson(int success, int attempts,
                                const std::string& success_key = "success");

/// Counts over a set of attempts.
struct Tally {
  int attempts = 0;
  int matching_total = 0, matching_correct = 0;
  int planner_failures = 0;
  int overall_attempts = 0, overall_success = 0;          // planner failures left out
  int grasp_place_attempts = 0, grasp_place_success = 0;  // ...and mismatches left out
  std::map<FailureCause, int> failures;                   // every cause, zeros included
  int physics_faults = 0;                                 // attempts, whatever their cause
  std::map<FailureCause, int> physics_faults_by_cause;    // kNone too; every cause, zeros included

  void Add(const AttemptRecord& a);
};

/// summary.json's content (see docs/benchmark.md for every field).
nlohmann::ordered_json Summarize(const RunInfo& info, const RunLog& log);

}  // namespace kittwin::bench
