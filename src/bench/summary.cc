#include "bench/summary.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/error.h"

namespace kittwin::bench {

using ojson = nlohmann::ordered_json;

ojson RunInfo::ToJson() const {
  ojson j;
  j["scene"] = scene;
  j["scene_name"] = scene_name;
  j["seed"] = seed;
  j["strategy"] = strategy;
  j["iterations"] = iterations;
  j["parts"] = part_names;
  j["part_set"] = part_set;
  return j;
}

RunInfo RunInfo::FromJson(const nlohmann::json& j, const std::string& where) {
  RunInfo r;
  try {
    r.scene = j.at("scene").get<std::string>();
    r.scene_name = j.at("scene_name").get<std::string>();
    r.seed = j.at("seed").get<uint64_t>();
    r.strategy = j.at("strategy").get<std::string>();
    r.iterations = j.at("iterations").get<int>();
    r.part_names = j.at("parts").get<std::vector<std::string>>();
    r.part_set = j.value("part_set", std::string());  // absent in results written before it
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where + ": not a run description: " + e.what());
  }
  return r;
}

std::string RunInfo::Difference(const RunInfo& o) const {
  if (scene != o.scene) return "scene ('" + scene + "' vs '" + o.scene + "')";
  if (scene_name != o.scene_name) return "scene_name";
  if (seed != o.seed)
    return "seed (" + std::to_string(seed) + " vs " + std::to_string(o.seed) + ")";
  if (strategy != o.strategy) return "strategy ('" + strategy + "' vs '" + o.strategy + "')";
  if (iterations != o.iterations) {
    return "iterations (" + std::to_string(iterations) + " vs " + std::to_string(o.iterations) +
           ")";
  }
  if (part_names != o.part_names) return "parts";
  if (part_set != o.part_set) return "part_set ('" + part_set + "' vs '" + o.part_set + "')";
  return "";
}

Interval Wilson(int success, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double p = static_cast<double>(success) / n;
  const double z2 = z * z;
  const double denom = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denom;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

void Tally::Add(const AttemptRecord& a) {
  ++attempts;
  if (failures.empty()) {
    for (FailureCause c : AllFailureCauses()) failures[c] = physics_faults_by_cause[c] = 0;
    physics_faults_by_cause[FailureCause::kNone] = 0;
  }
  if (!a.success()) ++failures[a.cause];
  if (a.physics_fault) {
    ++physics_faults;
    ++physics_faults_by_cause[a.cause];
  }
  // Matching is judged wherever the task got as far as choosing a hole.
  if (a.cause != FailureCause::kBroken || a.hole >= 0) {
    ++matching_total;
    if (a.match_correct) ++matching_correct;
  }
  if (a.cause == FailureCause::kPlanner) {
    ++planner_failures;
    return;
  }
  ++overall_attempts;
  if (a.success()) ++overall_success;
  if (a.match_correct) {
    ++grasp_place_attempts;
    if (a.success()) ++grasp_place_success;
  }
}

ojson RateJson(int success, int attempts, const std::string& success_key) {
  ojson j;
  j[success_key] = success;
  j["attempts"] = attempts;
  j["rate"] = attempts > 0 ? static_cast<double>(success) / attempts : 0.0;
  const Interval w = Wilson(success, attempts);
  j["wilson95"] = {w.lo, w.hi};
  return j;
}

namespace {

ojson Failures(const Tally& t) {
  ojson j = ojson::object();
  for (FailureCause c : AllFailureCauses()) {
    auto it = t.failures.find(c);
    j[ToString(c)] = it == t.failures.end() ? 0 : it->second;
  }
  return j;
}

// The attempts with a physics fault: how many, and by the cause the scorer gave them ("none":
// placed all the same).
ojson PhysicsFaults(const Tally& t) {
  ojson j;
  j["attempts"] = t.physics_faults;
  ojson by = ojson::object();
  for (FailureCause c : AllFailureCauses()) {
    auto it = t.physics_faults_by_cause.find(c);
    by[ToString(c)] = it == t.physics_faults_by_cause.end() ? 0 : it->second;
  }
  auto none = t.physics_faults_by_cause.find(FailureCause::kNone);
  by[ToString(FailureCause::kNone)] = none == t.physics_faults_by_cause.end() ? 0 : none->second;
  j["by_cause"] = by;
  return j;
}

// Mean and max of a list; {0, 0} when empty.
ojson Stats(const std::vector<double>& v) {
  ojson j;
  double sum = 0, mx = 0;
  for (double x : v) {
    sum += x;
    mx = std::max(mx, x);
  }
  j["n"] = v.size();
  j["mean"] = v.empty() ? 0.0 : sum / v.size();
  j["max"] = mx;
  return j;
}

struct Errors {
  std::vector<double> position_mm, angle_deg, slip_true_mm, slip_error_mm;
  void Add(const AttemptRecord& a) {
    if (a.position_error_m >= 0 && a.cause != FailureCause::kPlanner &&
        a.cause != FailureCause::kGraspLost && a.cause != FailureCause::kBroken) {
      position_mm.push_back(a.position_error_m * 1e3);
      angle_deg.push_back(std::abs(a.angle_error_rad) * 180.0 / M_PI);
    }
    if (a.slip_true_m.size() == 2) {
      slip_true_mm.push_back(std::hypot(a.slip_true_m[0], a.slip_true_m[1]) * 1e3);
      if (a.slip_measured_m.size() == 2) {
        slip_error_mm.push_back(std::hypot(a.slip_measured_m[0] - a.slip_true_m[0],
                                           a.slip_measured_m[1] - a.slip_true_m[1]) *
                                1e3);
      }
    }
  }
  ojson ToJson() const {
    ojson j;
    j["position_error_mm"] = Stats(position_mm);
    j["angle_error_deg"] = Stats(angle_deg);
    j["true_slip_mm"] = Stats(slip_true_mm);
    j["slip_measurement_error_mm"] = Stats(slip_error_mm);
    return j;
  }
};

}  // namespace

ojson Summarize(const RunInfo& info, const RunLog& log) {
  Tally all;
  Errors all_errors;
  std::vector<Tally> per(info.part_names.size());
  std::vector<Errors> per_errors(info.part_names.size());
  double sim_s = 0;
  int broken = 0, disturbed = 0, complete_kits = 0;
  for (const auto& r : log.iterations) {
    sim_s += r.sim_s;
    if (r.broken) ++broken;
    disturbed += static_cast<int>(r.disturbed.size());
  }
  for (const auto& a : log.attempts) {
    all.Add(a);
    all_errors.Add(a);
    if (a.part < 0 || a.part >= static_cast<int>(per.size())) {
      throw InputError("attempt of iteration " + std::to_string(a.iteration) + ": part " +
                       std::to_string(a.part) + " is not a part of the scene");
    }
    per[a.part].Add(a);
    per_errors[a.part].Add(a);
  }
  ojson j;
  j["scene"] = info.scene;
  j["scene_name"] = info.scene_name;
  j["part_set"] = info.part_set;
  j["strategy"] = info.strategy;
  j["seed"] = info.seed;
  j["iterations_requested"] = info.iterations;
  j["iterations"] = log.iterations.size();
  j["broken_iterations"] = broken;
  j["attempts"] = all.attempts;
  j["matching"] = {{"correct", all.matching_correct},
                   {"total", all.matching_total},
                   {"rate", all.matching_total > 0
                                ? static_cast<double>(all.matching_correct) / all.matching_total
                                : 0.0}};
  j["planner_failures"] = all.planner_failures;
  j["overall"] = RateJson(all.overall_success, all.overall_attempts);
  j["grasp_place"] = RateJson(all.grasp_place_success, all.grasp_place_attempts);
  // The kit at the end of each iteration: a placed part that a later attempt knocked out of its
  // pocket counts in "overall" (its own attempt succeeded) but not here.
  {
    std::map<int, int> placed;  // iteration -> parts its attempts placed
    for (const auto& a : log.attempts)
      if (a.success()) ++placed[a.iteration];
    for (const auto& r : log.iterations) {
      const int in = placed[r.iteration] - static_cast<int>(r.disturbed.size());
      if (!r.broken && r.attempts > 0 && in == r.attempts) ++complete_kits;
    }
  }
  j["disturbed"] = disturbed;
  j["overall_at_end"] = RateJson(all.overall_success - disturbed, all.overall_attempts);
  j["complete_kits"] = complete_kits;
  j["failures"] = Failures(all);
  j["physics_faults"] = PhysicsFaults(all);
  j["errors"] = all_errors.ToJson();
  ojson pp = ojson::object();
  for (size_t i = 0; i < per.size(); ++i) {
    const Tally& t = per[i];
    ojson p;
    p["index"] = i;
    p["attempts"] = t.attempts;
    p["matching"] = {{"correct", t.matching_correct}, {"total", t.matching_total}};
    p["planner_failures"] = t.planner_failures;
    p["overall"] = RateJson(t.overall_success, t.overall_attempts);
    p["grasp_place"] = RateJson(t.grasp_place_success, t.grasp_place_attempts);
    p["failures"] = Failures(t);
    p["physics_faults"] = t.physics_faults;
    p["errors"] = per_errors[i].ToJson();
    pp[info.part_names[i]] = p;
  }
  j["per_part"] = pp;
  j["sim_s"] = sim_s;
  return j;
}

}  // namespace kittwin::bench
