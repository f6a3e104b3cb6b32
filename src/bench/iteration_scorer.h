// Scores each attempt of one iteration against the physics world's truth as soon as it ends
// (bench/scoring.h's rules), writes its record to the AttemptSink, and logs (-vv) what no look
// of the task can see: the turn a part needs, its slip in the hand, where it hangs before the
// release, what it hangs on. Poses in W (m, rad); the world must outlive the scorer.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bench/runner.h"
#include "bench/scoring.h"
#include "common/pose.h"
#include "physics/world.h"
#include "scene/scene.h"
#include "task/kitting_task.h"

namespace kittwin::bench {

class IterationScorer : public task::TaskObserver {
 public:
  /// Remembers every part's start pose: an attempt is the part nearest its overview centroid.
  /// Starts the world's part watches afresh: each attempt's record judges every part's watch
  /// over the steps since the previous attempt ended (bench/scoring.h's JudgePhysics).
  IterationScorer(const scene::Scene& scene, physics::World& world, AttemptSink& sink,
                  const PhysicsBounds& bounds = DefaultPhysicsBounds());

  void OnEvent(task::TaskEvent e, const task::AttemptReport& a) override;
  void OnAttempt(const task::AttemptReport& a) override;
  /// The parts that their attempts placed and that are no longer fully inside their pockets now.
  std::vector<std::string> Disturbed() const;

  /// True if the object seen at `object_centroid_W` was a part (the one nearest, within 5 cm, of
  /// its start position) and the hole seen at `hole_centroid_W` that part's pocket: the records'
  /// match_correct, for matches no attempt has tried yet (the overviews' picture).
  bool MatchCorrect(const Eigen::Vector2d& object_centroid_W,
                    const Eigen::Vector2d& hole_centroid_W) const;

  /// Wall seconds of the attempt that just ended (records' wall_s); 0 when unset.
  std::function<double()> wall_of_attempt;

 private:
  int PartOf(const task::AttemptReport& a) const;
  int HoleOf(const task::AttemptReport& a) const;
  int PartNear(const Eigen::Vector2d& xy_W) const;        // -1 when none within 5 cm
  int PocketPartNear(const Eigen::Vector2d& xy_W) const;  // the part of that pocket, or -1
  PocketScore ScoreOf(int part) const;  // in its own pocket; a default score when it has none
  void LogTurnNeeded(task::TaskEvent e, int part) const;
  void LogMovedInHand(task::TaskEvent e, int part, const task::AttemptReport& a);
  void LogHangsOffPocket(int part, int tool, const task::AttemptReport& a) const;
  void LogCentroid(task::TaskEvent e, int part) const;
  void LogEndOfAttempt(const AttemptRecord& r) const;
  void WatchPhysics(AttemptRecord* r);  // judges the parts' watches, then resets them

  const scene::Scene& scene_;
  physics::World& world_;
  AttemptSink& sink_;
  PhysicsBounds bounds_;
  std::vector<Pose> start_;         // X_WP of every part at the start of the iteration
  std::vector<int> symmetry_;       // SymmetryOrderOf every part
  std::optional<Pose> X_TP_grasp_;  // the part in the tool frame at the final grasp
  std::vector<int> placed_;         // parts whose attempt succeeded, in attempt order
  Eigen::Vector2d prev_ = Eigen::Vector2d::Zero();
  std::optional<Eigen::Vector2d> slip_true_;
};

}  // namespace kittwin::bench
