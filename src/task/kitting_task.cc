#include "task/kitting_task.h"

#include "common/error.h"
#include "common/log.h"
#include "task/order.h"

namespace kittwin::task {

KittingTask::KittingTask(const CellDescription& cell, const StrategyParams& params, TaskHardware hw,
                         Perception& perception, Motion& motion)
    : p_(params),
      ports_{cell, hw, perception, motion},
      obstacles_(ports_, report_, p_.obstacles),
      moves_(ports_, obstacles_, p_.moves),
      hand_(ports_, obstacles_, p_.hand),
      looks_(ports_, moves_, p_.look),
      grasping_(ports_, obstacles_, moves_, hand_, looks_, p_.grasp),
      placing_(ports_, obstacles_, moves_, hand_, looks_, grasping_, p_.place) {
  KITTWIN_DEMAND(hw.arm && hw.gripper && hw.camera && hw.clock);
}

void KittingTask::Attempt(int obj, AttemptReport& a) {
  if (a.hole < 0) {
    a.status = AttemptStatus::kNoHole;
    a.stage = "match";
    return;
  }
  const Blob overview_hole = report_.holes[a.hole];
  const double look_yaw = moves_.CurrentYaw();
  hand_.ReopenAfterNarrowRelease();
  // 1. Close look above the object.
  obstacles_.Set(obj);
  Pose X_look;
  const std::optional<Blob> b = looks_.AtObject(obj, a, look_yaw, &X_look);
  if (!b) return;
  // 2. Grasp across the principal axis, release, look again from the same pose; repeat until
  // the last release moved the part less than the threshold (improved) or once (paper).
  Hold h = grasping_.Begin(obj, *b, look_yaw);
  ports_.Event(TaskEvent::kBeforeFirstGrasp, a);
  if (!grasping_.Measure(h, X_look, a)) return;
  // 3. The final grasp (raised where its release would otherwise be), and the lift.
  grasping_.RaiseForRelease(h, overview_hole, p_.place.release_gap_m,
                            placing_.ReleaseRaiseCap(overview_hole));
  if (!grasping_.Final(h, a)) return;
  // 4.-5. Close look above the matched hole, ICP for the rotation, the shift carried along;
  // place, release, retreat; with the closed loop, look at the result and correct it.
  placing_.Carry(h, overview_hole, a);
}

AttemptReport KittingTask::TryObject(int object,
                                     const std::optional<std::pair<int, int>>& deferred) {
  AttemptReport a;
  a.order = static_cast<int>(report_.attempts.size());
  a.object = object;
  if (deferred) {
    std::tie(a.plans, a.replans) = *deferred;
    a.retries = 1;
  }
  a.object_centroid_W = report_.objects[a.object].centroid_W;
  a.hole = report_.matches[a.object];
  if (a.hole >= 0) a.hole_centroid_W = report_.holes[a.hole].centroid_W;
  a.t_start_s = ports_.hw.clock->Now();
  Attempt(a.object, a);
  // Dropped on the way (the hand's status says so): look for it where it was and try again.
  for (int r = 0; r < p_.order.max_pick_retries && LostOnTheWay(a); ++r) {
    KITTWIN_LOG(kInfo, "object " << a.object << " was lost at " << a.stage << "; trying again");
    ports_.motion.SetHeld(std::nullopt, Pose::Identity());
    hand_.Open();
    obstacles_.Dropped(a.object);
    ++a.retries;
    a.status = AttemptStatus::kPlaced;
    a.stage.clear();
    a.message.clear();
    Attempt(a.object, a);
  }
  return a;
}

TaskReport KittingTask::Run(Rng& rng, TaskObserver* observer) {
  ports_.observer = observer;
  report_ = TaskReport{};
  moves_.Seed(rng);
  hand_.SetOpening(p_.hand.open_position);
  if (!ports_.hw.gripper->GetStatus().gACT && !ports_.hw.gripper->Activate(5.0)) {
    throw RuntimeFailure("the gripper did not activate");
  }
  hand_.UseMode(hand_.BaseMode());
  hand_.Open();

  // Overviews of the parts' area and of the box's area, and the matching.
  AttemptReport setup;
  looks_.Overviews(report_, setup);
  report_.matches =
      ports_.perception.Match(report_.objects, report_.holes, p_.order.global_matching);
  report_.matches.resize(report_.objects.size(), -1);
  obstacles_.StartRun();
  if (ports_.observer) ports_.observer->OnMatched(report_);
  ports_.Event(TaskEvent::kOverviewsDone, setup);

  std::vector<int> order = AttemptOrder(report_, rng, p_.order.place_lowest_first);
  // defer_blocked_picks: the plans of an object's first try, once it was put off
  std::vector<std::optional<std::pair<int, int>>> deferred(order.size());
  for (size_t k = 0; k < order.size(); ++k) {
    AttemptReport a = TryObject(order[k], deferred[order[k]]);
    // No plan reached the part before the hand touched it (a neighbour on the table stands where
    // every grasp's fingers would be): try it again after the others, which may have cleared it.
    if (Defer(a, p_.order, deferred[a.object].has_value(), k + 1 >= order.size())) {
      KITTWIN_LOG(kInfo, "object " << a.object << ": " << a.stage << " failed (" << a.message
                                   << "); trying it again after the others");
      deferred[a.object] = std::pair{a.plans, a.replans};
      order.push_back(a.object);
      continue;
    }
    if (a.status != AttemptStatus::kPlaced) {
      // Whatever happened, do not carry a part on to the next one.
      ports_.motion.SetHeld(std::nullopt, Pose::Identity());
      if (a.grasps > 0) hand_.Open();
    }
    a.t_end_s = ports_.hw.clock->Now();
    report_.attempts.push_back(a);
    if (ports_.observer) ports_.observer->OnAttempt(a);
  }
  report_.order = order;
  ports_.observer = nullptr;
  return report_;
}

}  // namespace kittwin::task
