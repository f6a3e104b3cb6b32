// The order of the attempts: which hole each object goes to (greedy or global matching), the
// objects in a random order (improved: the ones that will stand lowest out of the plate first),
// a part lost on the way tried again, a pick no plan reaches tried again after the others.
#pragma once

#include <vector>

#include "common/params.h"
#include "common/rng.h"
#include "task/task_report.h"

namespace kittwin::task {

struct OrderParams {
  bool global_matching = false;  // Hungarian assignment instead of greedy
  // The parts in the order of how far they will stand out of the plate (perceived height less
  // the matched pocket's depth), lowest first, instead of the random order.
  bool place_lowest_first = false;
  int max_pick_retries = 0;  // a part lost on the way: look where it was and try it again
  // No plan reaches a part before the hand touches it (its neighbours on the table stand where
  // every grasp's fingers would be): try it again once, after the others.
  bool defer_blocked_picks = false;
  /// Declared keys: the field names. `improved`: every one on, 2 retries.
  static OrderParams Read(const ParamSet& p, bool improved);
};

/// Every object of the report's overview in a random order from `rng`'s "order" stream; with
/// lowest_first then sorted (stably) by how far it will stand out of the plate: its perceived
/// height less its matched pocket's depth.
std::vector<int> AttemptOrder(const TaskReport& report, const Rng& rng, bool lowest_first);
/// A part lost on the way (the hand's status says so after the lift or the carry): worth looking
/// for where it was and trying again.
bool LostOnTheWay(const AttemptReport& a);
/// No plan reached the part before the hand touched it: defer_blocked_picks tries it again after
/// the others, once, unless it is the last one.
bool Defer(const AttemptReport& a, const OrderParams& p, bool deferred_before, bool last);

}  // namespace kittwin::task
