#include "task/order.h"

namespace kittwin::task {

OrderParams OrderParams::Read(const ParamSet& p, bool improved) {
  OrderParams s;
  if (improved) {
    s.global_matching = true;
    s.place_lowest_first = true;
    s.max_pick_retries = 2;
    s.defer_blocked_picks = true;
  }
  s.global_matching = p.Bool("global_matching", s.global_matching);
  s.place_lowest_first = p.Bool("place_lowest_first", s.place_lowest_first);
  s.max_pick_retries = p.Int("max_pick_retries", s.max_pick_retries, 0, 10);
  s.defer_blocked_picks = p.Bool("defer_blocked_picks", s.defer_blocked_picks);
  return s;
}

}  // namespace kittwin::task
