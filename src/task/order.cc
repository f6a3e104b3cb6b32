#include "task/order.h"

#include <algorithm>
#include <cmath>
#include <utility>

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

std::vector<int> AttemptOrder(const TaskReport& report, const Rng& rng, bool lowest_first) {
  std::vector<int> order(report.objects.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  Rng order_rng = rng.Derive("order");
  for (size_t i = order.size(); i > 1; --i) {
    std::swap(order[i - 1], order[order_rng.UniformInt(0, static_cast<int64_t>(i) - 1)]);
  }
  // place_lowest_first: the parts that will stand out of the plate the least are placed first,
  // so that the fingers of a release meet fewer tall neighbours.
  if (lowest_first) {
    auto proud = [&](int obj) {
      const Blob& b = report.objects[obj];
      const int h = report.matches[obj];
      return b.step_m - (h >= 0 ? std::abs(report.holes[h].step_m) : 0.0);
    };
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return proud(x) < proud(y); });
  }
  return order;
}

bool LostOnTheWay(const AttemptReport& a) {
  return a.status == AttemptStatus::kGraspLost && (a.stage == "lift" || a.stage == "carry");
}

bool Defer(const AttemptReport& a, const OrderParams& p, bool deferred_before, bool last) {
  return p.defer_blocked_picks && a.status == AttemptStatus::kPlanner && a.grasps == 0 &&
         !deferred_before && !last;
}

}  // namespace kittwin::task
