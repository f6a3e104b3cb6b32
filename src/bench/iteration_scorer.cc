#include "bench/iteration_scorer.h"

#include <cmath>

#include "common/log.h"
#include "geometry/polygon_ops.h"
#include "scene/layout.h"

namespace kittwin::bench {

using task::TaskEvent;

IterationScorer::IterationScorer(const scene::Scene& scene, physics::World& world,
                                 AttemptSink& sink, const PhysicsBounds& bounds)
    : scene_(scene), world_(world), sink_(sink), bounds_(bounds) {
  for (int i = 0; i < world.num_parts(); ++i) start_.push_back(world.TruePartPose(i));
  world_.ResetPartWatches();
  for (const scene::PartSpec& p : scene.parts) symmetry_.push_back(SymmetryOrderOf(p));
}

void IterationScorer::OnEvent(TaskEvent e, const task::AttemptReport& a) {
  if (e == TaskEvent::kOverviewsDone) return;
  const int part = PartOf(a);
  if (part < 0) return;
  const Eigen::Vector2d xy = world_.TruePartPose(part).translation().head<2>();
  if (e == TaskEvent::kFirstReleaseDone || e == TaskEvent::kFinalGraspClosed)
    LogTurnNeeded(e, part);
  LogMovedInHand(e, part, a);
  if (e == TaskEvent::kFinalGraspClosed || e == TaskEvent::kReleased ||
      e == TaskEvent::kBeforeRelease) {
    KITTWIN_LOG(kDebug, "truth: " << scene_.parts[part].name << " at "
                                  << world_.TruePartPose(part).translation().transpose()
                                  << (e == TaskEvent::kReleased        ? " when released"
                                      : e == TaskEvent::kBeforeRelease ? " before the release"
                                                                       : " when grasped"));
  }
  if (e == TaskEvent::kBeforeFirstGrasp) {
    prev_ = xy;
    slip_true_.reset();
  } else if (e == TaskEvent::kFirstReleaseDone || e == TaskEvent::kGraspClosed) {
    LogCentroid(e, part);
    if (e == TaskEvent::kGraspClosed) return;
    slip_true_ = xy - prev_;
    prev_ = xy;
  }
}

void IterationScorer::OnAttempt(const task::AttemptReport& a) {
  AttemptRecord r;
  r.part = PartOf(a);
  if (r.part < 0) r.part = 0;  // nothing near the detection: scored as the first part's miss
  r.part_name = scene_.parts[r.part].name;
  r.hole = HoleOf(a);
  r.match_correct = r.hole >= 0 && r.hole == r.part;
  r.planner = a.status == task::AttemptStatus::kPlanner ? task::ToString(a.planner) : "solved";
  r.replans = a.replans;
  r.grasps = a.grasps;
  if (a.slip_measured_W) r.slip_measured_m = {a.slip_measured_W->x(), a.slip_measured_W->y()};
  if (slip_true_) r.slip_true_m = {slip_true_->x(), slip_true_->y()};
  const PocketScore score = ScoreOf(r.part);
  r.position_error_m = score.position_error_m;
  r.angle_error_rad = score.angle_error_rad;
  r.fully_inside = score.fully_inside;
  r.cause = ClassifyAttempt(r.match_correct, task::ToString(a.status), score);
  r.note = std::string(task::ToString(a.status)) + (a.stage.empty() ? "" : " at " + a.stage) +
           (a.message.empty() ? "" : ": " + a.message);
  r.sim_s = a.t_end_s - a.t_start_s;
  r.wall_s = wall_of_attempt ? wall_of_attempt() : 0.0;
  WatchPhysics(&r);
  LogEndOfAttempt(r);
  for (int part : placed_)  // who knocked whom out (-vv)
    if (!ScoreOf(part).fully_inside) {
      KITTWIN_LOG(kDebug, "truth: " << scene_.parts[part].name << " is out of its pocket after "
                                    << "the attempt of " << r.part_name);
    }
  if (r.success()) placed_.push_back(r.part);
  sink_.Record(r);
  slip_true_.reset();
}

void IterationScorer::WatchPhysics(AttemptRecord* r) {
  std::vector<std::pair<std::string, physics::PartWatch>> watches;
  for (int i = 0; i < world_.num_parts(); ++i)
    if (world_.has_part(i)) watches.push_back({scene_.parts[i].name, world_.PartWatchOf(i)});
  JudgePhysics(watches, bounds_, r);
  world_.ResetPartWatches();
  if (r->physics_fault) {
    KITTWIN_LOG(kWarn, "attempt of " << r->part_name << ": physics fault: "
                                      << r->physics_fault_note);
  }
}

std::vector<std::string> IterationScorer::Disturbed() const {
  std::vector<std::string> out;
  for (int part : placed_)
    if (!ScoreOf(part).fully_inside) out.push_back(scene_.parts[part].name);
  return out;
}

bool IterationScorer::MatchCorrect(const Eigen::Vector2d& object_centroid_W,
                                   const Eigen::Vector2d& hole_centroid_W) const {
  const int part = PartNear(object_centroid_W);
  return part >= 0 && PocketPartNear(hole_centroid_W) == part;
}

int IterationScorer::PartOf(const task::AttemptReport& a) const {
  return PartNear(a.object_centroid_W);
}

int IterationScorer::HoleOf(const task::AttemptReport& a) const {
  return a.hole < 0 ? -1 : PocketPartNear(a.hole_centroid_W);
}

int IterationScorer::PartNear(const Eigen::Vector2d& xy_W) const {
  int best = -1;
  double best_d = 0.05;
  for (size_t i = 0; i < start_.size(); ++i) {
    const double d = (start_[i].translation().head<2>() - xy_W).norm();
    if (d < best_d) best_d = d, best = static_cast<int>(i);
  }
  return best;
}

int IterationScorer::PocketPartNear(const Eigen::Vector2d& xy_W) const {
  int best = -1;
  double best_d = 0.05;
  for (size_t k = 0; k < scene_.box.pockets.size(); ++k) {
    const double d =
        (world_.TruePocketPose(static_cast<int>(k)).translation().head<2>() - xy_W).norm();
    if (d < best_d) best_d = d, best = scene_.box.pockets[k].part;
  }
  return best;
}

PocketScore IterationScorer::ScoreOf(int part) const {
  const int pocket = scene::PocketOfPart(scene_, part);
  if (pocket < 0) return PocketScore{};
  return ScoreInPocket(scene_.parts[part], world_.TruePartPose(part), scene_.box.pockets[pocket],
                       world_.TruePocketPose(pocket), world_.options().margin_m, symmetry_[part]);
}

// The rotation the place needs, from the truth: pocket (ideal part pose) yaw - part yaw.
void IterationScorer::LogTurnNeeded(TaskEvent e, int part) const {
  const int pocket = scene::PocketOfPart(scene_, part);
  if (pocket < 0) return;
  const Pose X_WPi = world_.TruePocketPose(pocket) * scene_.box.pockets[pocket].X_HP;
  const Eigen::Matrix3d R = world_.TruePartPose(part).linear();
  const double need = std::remainder(
      Yaw(X_WPi) - Yaw(R), 2 * M_PI);
  KITTWIN_LOG(kDebug, "truth: " << scene_.parts[part].name << " needs a turn of "
                                << need * 180 / M_PI << " deg "
                                << (e == TaskEvent::kFinalGraspClosed ? "in the hand"
                                                                      : "on the table"));
}

// How the part moved in the hand between the final grasp and the release: the slip that no
// look of the task can see.
void IterationScorer::LogMovedInHand(TaskEvent e, int part, const task::AttemptReport& a) {
  const int tool = world_.FindLink("tool_point");
  if (e == TaskEvent::kFinalGraspClosed && tool >= 0) {
    X_TP_grasp_ = world_.LinkPose(tool).inverse() * world_.TruePartPose(part);
  } else if (e == TaskEvent::kBeforeRelease && tool >= 0 && X_TP_grasp_) {
    const Pose X_TP = world_.LinkPose(tool).inverse() * world_.TruePartPose(part);
    const Eigen::Vector3d d = (X_TP.translation() - X_TP_grasp_->translation()) * 1e3;
    const Eigen::Matrix3d R = X_TP_grasp_->linear().transpose() * X_TP.linear();
    KITTWIN_LOG(kDebug, "truth: " << scene_.parts[part].name << " moved in the hand by ("
                                  << d.transpose() << ") mm, turned "
                                  << Yaw(R) * 180 / M_PI
                                  << " deg about the tool axis, before the release");
    X_TP_grasp_.reset();
    LogHangsOffPocket(part, tool, a);
  }
}

// Where it hangs over its own pocket (the ideal seated pose's xy and yaw) before letting go.
void IterationScorer::LogHangsOffPocket(int part, int tool, const task::AttemptReport& a) const {
  const int pocket = scene::PocketOfPart(scene_, part);
  if (pocket < 0) return;
  const Pose X_WPi = world_.TruePocketPose(pocket) * scene_.box.pockets[pocket].X_HP;
  const Pose X_WP = world_.TruePartPose(part);
  const Eigen::Vector2d off = (X_WP.translation() - X_WPi.translation()).head<2>() * 1e3;
  const double turn = std::remainder(
      Yaw(X_WP) - Yaw(X_WPi), 2 * M_PI);
  const Eigen::Vector2d aim = (a.place_aim_W - X_WPi.translation().head<2>()) * 1e3;
  const Eigen::Vector2d tool_off =
      (world_.LinkPose(tool).translation().head<2>() - a.place_target_W) * 1e3;
  KITTWIN_LOG(kDebug, "truth: " << scene_.parts[part].name << " hangs off its pocket by ("
                                << off.transpose() << ") mm, turned " << turn * 180 / M_PI
                                << " deg, before the release; aimed at (" << aim.transpose()
                                << ") mm off the pocket, tool (" << tool_off.transpose()
                                << ") mm off its target");
}

// The centroid of the footprint (the camera's centroid), not the body origin.
void IterationScorer::LogCentroid(TaskEvent e, int part) const {
  const Pose X_WP = world_.TruePartPose(part);
  const Eigen::Vector2d c = geometry::Centroid(scene_.parts[part].footprint);
  const Eigen::Matrix3d R = X_WP.linear();
  KITTWIN_LOG(kDebug,
              "truth: " << scene_.parts[part].name << " centroid at "
                        << (X_WP * Eigen::Vector3d(c.x(), c.y(), 0)).head<2>().transpose()
                        << " yaw " << Yaw(R) * 180 / M_PI
                        << (e == TaskEvent::kGraspClosed ? " held" : " after the release"));
}

// Where the part ended, and, off the table and the box (on the hand?), what it touches.
void IterationScorer::LogEndOfAttempt(const AttemptRecord& r) const {
  const Eigen::Vector3d p_end = world_.TruePartPose(r.part).translation();
  KITTWIN_LOG(kDebug, "truth: " << r.part_name << " at " << p_end.transpose()
                                << " at the end of its attempt");
  if (p_end.z() <= 0.1) return;
  std::string touching;
  for (int l = 0; l < world_.num_links(); ++l)
    if (world_.LinkTouches(l, r.part, 0.002)) touching += " " + world_.link_name(l);
  KITTWIN_LOG(kDebug, "truth: " << r.part_name << " hangs on" << touching << ", penetration "
                                << world_.MaxPenetration(r.part) * 1000 << " mm");
}

}  // namespace kittwin::bench
