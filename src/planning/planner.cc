#include "planning/planner.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <sstream>

#include "common/error.h"
#include "common/rng.h"

namespace kittwin::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using robot::JointVector;

constexpr double kPi = 3.141592653589793;
// Absolute allowance of the long-path check: short moves may detour this much (rad).
constexpr double kLengthAllowanceRad = 1.0;
const std::vector<std::string> kPlanners = {"RRTConnect", "RRT",  "KPIECE1", "BKPIECE1",
                                            "LBKPIECE1",  "SBL",  "EST",     "PRM"};

uint32_t Seed32(uint64_t x) { return static_cast<uint32_t>(MixSeed(x) >> 32) | 1u; }

// A uniform sampler whose random stream is seeded by the query, not by OMPL's global sequence.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

template <class P>
class Seeded : public P {
 public:
  Seeded(const ob::SpaceInformationPtr& si, uint32_t seed) : P(si) { this->rng_.setLocalSeed(seed); }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, uint32_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

// Counts every check; locked because PRM checks from a second thread.
class Checker : public ob::StateValidityChecker {
 public:
  Checker(const ob::SpaceInformationPtr& si, CollisionScene* scene)
      : ob::StateValidityChecker(si), scene_(scene) {}
  bool isValid(const ob::State* state) const override {
    const auto* v = state->as<ob::RealVectorStateSpace::StateType>();
    JointVector q;
    for (int j = 0; j < 6; ++j) q[j] = v->values[j];
    std::lock_guard<std::mutex> lock(mu_);
    ++count_;
    return scene_->IsValid(q);
  }
  int64_t count() const { return count_.load(); }

 private:
  CollisionScene* scene_;
  mutable std::mutex mu_;
  mutable std::atomic<int64_t> count_{0};
};

ob::PlannerPtr MakePlanner(const std::string& name, const ob::SpaceInformationPtr& si,
                           uint32_t seed) {
  if (name == "RRTConnect") return std::make_shared<Seeded<og::RRTConnect>>(si, seed);
  if (name == "RRT") return std::make_shared<Seeded<og::RRT>>(si, seed);
  if (name == "KPIECE1") return std::make_shared<Seeded<og::KPIECE1>>(si, seed);
  if (name == "BKPIECE1") return std::make_shared<Seeded<og::BKPIECE1>>(si, seed);
  if (name == "LBKPIECE1") return std::make_shared<Seeded<og::LBKPIECE1>>(si, seed);
  if (name == "SBL") return std::make_shared<Seeded<og::SBL>>(si, seed);
  if (name == "EST") return std::make_shared<Seeded<og::EST>>(si, seed);
  if (name == "PRM") return std::make_shared<Seeded<og::PRM>>(si, seed);
  throw InputError("planning: key 'planner': value '" + name + "' is not a known planner");
}

std::vector<JointVector> ToPath(const og::PathGeometric& p) {
  std::vector<JointVector> out;
  for (size_t i = 0; i < p.getStateCount(); ++i) {
    const auto* v = p.getState(i)->as<ob::RealVectorStateSpace::StateType>();
    JointVector q;
    for (int j = 0; j < 6; ++j) q[j] = v->values[j];
    out.push_back(q);
  }
  return out;
}

// theta + 2 pi k within [lo, hi] nearest target, NaN if none.
double NearestRep(double theta, double lo, double hi, double target) {
  const double k0 = std::round((target - theta) / (2 * kPi));
  double best = std::numeric_limits<double>::quiet_NaN(), best_d = 1e300;
  for (int dk = -1; dk <= 1; ++dk) {
    const double c = theta + (k0 + dk) * 2 * kPi;
    if (c < lo || c > hi) continue;
    if (std::abs(c - target) < best_d) {
      best_d = std::abs(c - target);
      best = c;
    }
  }
  return best;
}

}  // namespace

const char* ToString(PlanStatus s) {
  switch (s) {
    case PlanStatus::kSolved: return "solved";
    case PlanStatus::kNoPath: return "no_path";
    case PlanStatus::kInvalidStart: return "invalid_start";
    case PlanStatus::kInvalidGoal: return "invalid_goal";
    case PlanStatus::kIkFailed: return "ik_failed";
  }
  return "?";
}

PlannerParams PlannerParams::FromParams(const ParamSet& p) {
  PlannerParams o;
  o.planner = p.Choice("planner", o.planner, kPlanners);
  o.max_checks = p.Int("max_checks", o.max_checks, 100, 100000000);
  o.simplify = p.Bool("simplify", o.simplify);
  o.simplify_max_checks = p.Int("simplify_max_checks", o.simplify_max_checks, 0, 100000000);
  o.range_rad = p.Double("range", o.range_rad, 0.0, 10.0);
  o.resolution_rad = p.Double("resolution", o.resolution_rad, 1e-4, 0.5);
  o.max_path_length_factor = p.Double("max_path_length_factor", o.max_path_length_factor, 0.0, 1000.0);
  o.retries = p.Int("retries", o.retries, 0, 1000);
  o.bounds_window_rad = p.Double("bounds_window", o.bounds_window_rad, 0.1, 4 * kPi);
  o.ik_goals = p.Int("ik_goals", o.ik_goals, 1, 8);
  o.ik_fallback = p.Bool("ik_fallback", o.ik_fallback);
  return o;
}

double PathLength(const std::vector<JointVector>& path) {
  double L = 0.0;
  for (size_t i = 0; i + 1 < path.size(); ++i) L += (path[i + 1] - path[i]).norm();
  return L;
}

void Planner::EnsureOmplSeeded() {
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(20160101u);  // fixed: every query seeds its own streams locally
  });
}

Planner::Planner(CollisionScene* scene, const PlannerParams& params)
    : scene_(scene), params_(params) {
  EnsureOmplSeeded();
  if (std::find(kPlanners.begin(), kPlanners.end(), params.planner) == kPlanners.end())
    throw InputError("planning: key 'planner': value '" + params.planner + "' is not a known planner");
}

PlanResult Planner::Plan(const JointVector& start, const JointVector& goal, uint64_t seed) {
  return PlanToGoals(start, {goal}, seed);
}

PlanResult Planner::PlanToPose(const JointVector& start, const Pose& X_WF,
                               const robot::Ur10Kinematics& kin, uint64_t seed) {
  PlanResult r;
  const std::vector<JointVector> sols = kin.InverseAll(scene_->X_WR().inverse() * X_WF);
  if (sols.empty()) {
    r.status = PlanStatus::kIkFailed;
    r.message = "no inverse kinematics solution for the goal pose";
    return r;
  }
  std::vector<std::pair<double, JointVector>> ranked;
  const JointVector lo = scene_->lower(), hi = scene_->upper();
  for (const JointVector& s : sols) {
    JointVector q;
    bool ok = true;
    for (int j = 0; j < 6 && ok; ++j) {
      q[j] = NearestRep(s[j], lo[j], hi[j], start[j]);
      ok = !std::isnan(q[j]);
    }
    if (ok) ranked.emplace_back((q - start).norm(), q);
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<JointVector> valid;
  for (const auto& [d, q] : ranked)
    if (scene_->IsValid(q)) valid.push_back(q);
  if (valid.empty()) {
    r.status = PlanStatus::kInvalidGoal;
    r.message = "every inverse kinematics solution of the goal pose collides";
    return r;
  }
  const size_t n = std::min(valid.size(), static_cast<size_t>(params_.ik_goals));
  PlanResult first = PlanToGoals(start, {valid.begin(), valid.begin() + n}, seed);
  if (first.status == PlanStatus::kSolved || !params_.ik_fallback || n == valid.size())
    return first;
  // Fallback: every valid IK solution as a goal (another arm configuration may be reachable).
  PlanResult second = PlanToGoals(start, valid, MixSeed(seed ^ 0xF00Dull));
  second.attempts += first.attempts;
  second.retries += first.attempts;  // the fallback's attempts count as retries
  second.rejected_long += first.rejected_long;
  second.rejected_dense += first.rejected_dense;
  second.checks += first.checks;
  if (second.status != PlanStatus::kSolved)
    second.message = first.message + "; with all " + std::to_string(valid.size()) +
                     " IK goals: " + second.message;
  return second;
}

PlanResult Planner::PlanToGoals(const JointVector& start, const std::vector<JointVector>& goals,
                                uint64_t seed) {
  PlanResult r;
  const int64_t checks0 = scene_->num_checks();
  auto finish = [&](PlanStatus s, const std::string& msg) {
    r.status = s;
    r.message = msg;
    r.checks = scene_->num_checks() - checks0;
    r.length_rad = PathLength(r.path);
    return r;
  };
  if (!scene_->IsValid(start)) return finish(PlanStatus::kInvalidStart, "start state is invalid");
  std::vector<JointVector> valid_goals;
  for (const JointVector& g : goals)
    if (scene_->IsValid(g)) valid_goals.push_back(g);
  if (valid_goals.empty()) return finish(PlanStatus::kInvalidGoal, "goal state is invalid");
  // A free straight line needs no planner.
  for (const JointVector& g : valid_goals) {
    if (scene_->IsSegmentValid(start, g)) {
      r.path = {start, g};
      r.attempts = 1;
      return finish(PlanStatus::kSolved, "");
    }
  }

  const JointVector lo = scene_->lower(), hi = scene_->upper();
  std::string last_failure = "no path found within the check budget";
  for (int attempt = 0; attempt <= params_.retries; ++attempt) {
    r.attempts = attempt + 1;
    r.retries = attempt;
    const uint64_t aseed = MixSeed(seed ^ (0x9E3779B97F4A7C15ull * (attempt + 1)));
    auto space = std::make_shared<ob::RealVectorStateSpace>(6);
    ob::RealVectorBounds bounds(6);
    for (int j = 0; j < 6; ++j) {
      double mn = start[j], mx = start[j];
      for (const JointVector& g : valid_goals) {
        mn = std::min(mn, g[j]);
        mx = std::max(mx, g[j]);
      }
      bounds.setLow(j, std::max(lo[j], mn - params_.bounds_window_rad));
      bounds.setHigh(j, std::min(hi[j], mx + params_.bounds_window_rad));
    }
    space->setBounds(bounds);
    auto sampler_count = std::make_shared<uint64_t>(0);
    space->setStateSamplerAllocator([aseed, sampler_count](const ob::StateSpace* s) {
      return std::make_shared<SeededSampler>(s, Seed32(aseed + 1000 + (*sampler_count)++));
    });
    auto si = std::make_shared<ob::SpaceInformation>(space);
    auto checker = std::make_shared<Checker>(si, scene_);
    si->setStateValidityChecker(checker);
    si->setStateValidityCheckingResolution(params_.resolution_rad / space->getMaximumExtent());
    si->setup();

    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<ob::RealVectorStateSpace> s(space);
    for (int j = 0; j < 6; ++j) s[j] = start[j];
    pdef->addStartState(s);
    auto goal_states = std::make_shared<ob::GoalStates>(si);
    for (const JointVector& g : valid_goals) {
      ob::ScopedState<ob::RealVectorStateSpace> gs(space);
      for (int j = 0; j < 6; ++j) gs[j] = g[j];
      goal_states->addState(gs);
    }
    pdef->setGoal(goal_states);

    ob::PlannerPtr planner = MakePlanner(params_.planner, si, Seed32(aseed + 1));
    if (params_.range_rad > 0.0 && planner->params().hasParam("range"))
      planner->params().setParam("range", std::to_string(params_.range_rad));
    planner->setProblemDefinition(pdef);
    planner->setup();
    const int64_t budget = params_.max_checks;
    int64_t ptc_calls = 0;
    const ob::PlannerTerminationCondition ptc([&] {
      return checker->count() >= budget || ++ptc_calls > 20 * budget;
    });
    const ob::PlannerStatus st = planner->solve(ptc);
    if (st != ob::PlannerStatus::EXACT_SOLUTION) {
      last_failure = std::string("attempt ") + std::to_string(attempt + 1) + ": " + st.asString() +
                     " after " + std::to_string(checker->count()) + " checks";
      continue;
    }
    auto* found = pdef->getSolutionPath()->as<og::PathGeometric>();
    og::PathGeometric raw(*found);
    og::PathGeometric path(*found);
    if (params_.simplify) {
      SeededSimplifier simplifier(si, Seed32(aseed + 2));
      const int64_t c0 = checker->count();
      const int64_t sbudget = params_.simplify_max_checks;
      const ob::PlannerTerminationCondition sptc(
          [&] { return checker->count() - c0 >= sbudget; });
      simplifier.simplify(path, sptc);
    }
    // Dense re-check at 1 degree: discrete checking during planning guarantees no clearance.
    std::vector<JointVector> candidate = ToPath(path);
    if (!scene_->IsPathValid(candidate)) {
      candidate = ToPath(raw);
      if (!scene_->IsPathValid(candidate)) {
        ++r.rejected_dense;
        last_failure = "attempt " + std::to_string(attempt + 1) + ": path failed the dense check";
        continue;
      }
    }
    candidate.front() = start;  // exact ends (OMPL copies them; keep bit-exact inputs)
    if (params_.max_path_length_factor > 0.0) {
      const double straight = (candidate.back() - start).norm();
      const double limit = params_.max_path_length_factor * straight + kLengthAllowanceRad;
      const double len = PathLength(candidate);
      if (len > limit) {
        ++r.rejected_long;
        std::ostringstream ss;
        ss << "attempt " << attempt + 1 << ": path of " << len << " rad rejected (limit " << limit
           << " rad)";
        last_failure = ss.str();
        continue;
      }
    }
    r.path = std::move(candidate);
    return finish(PlanStatus::kSolved, "");
  }
  r.path.clear();
  return finish(PlanStatus::kNoPath, last_failure);
}

}  // namespace kittwin::planning
