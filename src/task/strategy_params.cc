#include "task/strategy_params.h"

#include "common/error.h"

namespace kittwin::task {

namespace {
// Bare keys, then "<strategy>.key" on top (prefixes of the other strategy are left out).
ParamSet EffectiveSection(const std::string& strategy, const ParamSet& section) {
  ParamSet out(section.context());
  for (const auto& [k, v] : section.values()) {
    if (k.rfind("paper.", 0) != 0 && k.rfind("improved.", 0) != 0) out.Set(k, v);
  }
  const std::string prefix = strategy + ".";
  for (const auto& [k, v] : section.values()) {
    if (k.rfind(prefix, 0) == 0) out.Set(k.substr(prefix.size()), v, "as " + k);
  }
  return out;
}
}  // namespace

StrategyParams StrategyParams::FromParamSet(const std::string& strategy, const ParamSet& section) {
  if (strategy != "paper" && strategy != "improved") {
    throw InputError("option --strategy: value '" + strategy + "' must be paper or improved");
  }
  // Both strategies' keys are checked, whichever runs, so a typo never waits for the other one.
  const std::string other = strategy == "paper" ? "improved" : "paper";
  for (const auto& [k, v] : section.values()) {
    if (k.rfind(other + ".", 0) == 0) {
      Build(other, EffectiveSection(other, section));
      break;
    }
  }
  return Build(strategy, EffectiveSection(strategy, section));
}

StrategyParams StrategyParams::Build(const std::string& strategy, const ParamSet& p) {
  if (strategy != "paper" && strategy != "improved") {
    throw InputError("option --strategy: value '" + strategy + "' must be paper or improved");
  }
  const bool improved = strategy == "improved";
  StrategyParams s;
  s.name = strategy;
  s.order = OrderParams::Read(p, improved);
  s.moves = MoveParams::Read(p, improved);
  s.obstacles = ObstacleParams::Read(p, improved);
  s.hand = HandParams::Read(p, improved);
  s.look = LookParams::Read(p, improved);
  s.grasp = GraspParams::Read(p, improved);
  s.place = PlaceParams::Read(p, improved, s.hand);
  p.RejectUnknown();
  return s;
}

}  // namespace kittwin::task
