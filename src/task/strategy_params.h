// The kitting strategy's switches and settings (the scene's `strategy:` section, keys as the
// field names of each unit's parameters: order, moves, obstacles, hand, look, grasp, place).
// `paper` is the published strategy; `improved` turns on every improvement, and
// each one can be switched alone in the scene or with --set strategy.<key>=<value>; keys under
// `paper:` / `improved:` apply to that strategy only.
// FromParamSet throws InputError naming the key for a bad value or an unknown key.
#pragma once

#include <string>

#include "common/params.h"
#include "task/grasp.h"
#include "task/hand.h"
#include "task/look.h"
#include "task/moves.h"
#include "task/obstacles.h"
#include "task/order.h"
#include "task/place.h"

namespace kittwin::task {

struct StrategyParams {
  std::string name = "paper";
  OrderParams order;         // matching, the order, retries (order.h)
  MoveParams moves;          // re-checks, re-plans, the escape, the transit height (moves.h)
  ObstacleParams obstacles;  // the placed parts as obstacles (obstacles.h)
  HandParams hand;           // opening, modes, preshape, release opening, heights (hand.h)
  LookParams look;           // close looks, re-looks, views, ICP (look.h)
  GraspParams grasp;         // the measuring grasps, drift, the raised grasp (grasp.h)
  PlaceParams place;         // descent, insertion, the closed loop (place.h)

  /// Defaults of `strategy` ("paper" or "improved"; InputError otherwise) overridden by the
  /// section's bare keys, then by its "<strategy>.key" keys (a nested `paper:` or `improved:`
  /// map in the scene), then RejectUnknown().
  static StrategyParams FromParamSet(const std::string& strategy, const ParamSet& section);

 private:
  static StrategyParams Build(const std::string& strategy, const ParamSet& effective);
};

}  // namespace kittwin::task
