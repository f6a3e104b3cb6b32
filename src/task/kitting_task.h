// The kitting strategy of Rofalis et al. 2016 (section 3) and its improved variant, written only
// against the hardware interfaces (hw::Arm, Gripper, RgbdCamera, Clock), a Perception and a
// Motion port and the CellDescription: it never sees ground truth, so the same code drives the
// real cell. Run() reports what the task measured per attempt; the benchmark scores it. Expected
// failures (no path, lost grasp, arm stop) end an attempt with a status; devices gone throw.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "common/depth_frame.h"
#include "common/rng.h"
#include "hw/arm.h"
#include "hw/gripper.h"
#include "hw/rgbd_camera.h"
#include "task/cell_description.h"
#include "task/motion.h"
#include "task/perception.h"
#include "task/strategy_params.h"

namespace kittwin::task {

struct TaskHardware {
  hw::Arm* arm = nullptr;
  hw::Gripper* gripper = nullptr;
  hw::RgbdCamera* camera = nullptr;
  hw::Clock* clock = nullptr;
};

/// How an attempt ended, from the task's point of view.
enum class AttemptStatus {
  kPlaced,      // released over the hole (whether it went in is for the scorer)
  kNoHole,      // matching gave this object no hole
  kNotSeen,     // the close look did not find the object or the hole again
  kPlanner,     // a plan failed (planner outcome in the report)
  kGraspLost,   // the fingers closed on nothing
  kArmStopped,  // the arm did not finish a motion
};
const char* ToString(AttemptStatus status);

struct AttemptReport {
  int order = 0;    // position in the order (random; improved: lowest first, place_lowest_first)
  int object = -1;  // index into TaskReport::objects (the overview)
  Eigen::Vector2d object_centroid_W = Eigen::Vector2d::Zero();  // overview measurement
  int hole = -1;  // index into TaskReport::holes, -1 none
  Eigen::Vector2d hole_centroid_W = Eigen::Vector2d::Zero();
  AttemptStatus status = AttemptStatus::kPlaced;
  PlanOutcome planner = PlanOutcome::kSolved;  // the failing plan's outcome, else kSolved
  std::string stage;                           // the step that ended it early, or "done"
  std::string message;
  int plans = 0, replans = 0;  // plans made; extra ones after a failed plan or check
  int grasps = 0;              // closings of the gripper on this object
  int corrections = 0;         // closed-loop re-placements
  int retries = 0;             // attempts made again after the part was lost on the way
  std::optional<Eigen::Vector2d> slip_measured_W;  // centroid shift of the last release, W xy
  double place_rotation_rad = 0;                   // ICP rotation applied
  Eigen::Vector2d place_target_W = Eigen::Vector2d::Zero();  // where the tool released
  Eigen::Vector2d place_aim_W = Eigen::Vector2d::Zero();     // where the part's centroid was aimed
  double t_start_s = 0, t_end_s = 0;                         // clock time
};

struct TaskReport {
  std::vector<Blob> objects, holes;  // the overviews
  std::vector<int> matches;          // hole per object
  std::vector<int> order;            // objects in the order tried (a deferred one twice)
  std::vector<AttemptReport> attempts;
};

/// Moments the benchmark (or a viewer) may want to look at; the task does not depend on them.
enum class TaskEvent {
  kOverviewsDone,
  kBeforeFirstGrasp,  // above the object, before the fingers first touch it
  kFirstReleaseDone,  // released after a grasp, arm back at the look pose
  kGraspClosed,       // after every closing of the fingers on the part
  kFinalGraspClosed,  // holding the part for the transfer
  kBeforeRelease,     // over the hole at the release height, still holding the part
  kReleased,          // released over the hole
};

class TaskObserver {
 public:
  virtual ~TaskObserver() = default;
  virtual void OnFrame(const std::string& /*step*/, const PosedFrame& /*frame*/) {}
  virtual void OnEvent(TaskEvent /*event*/, const AttemptReport& /*attempt*/) {}
  /// After each attempt, before the next begins.
  virtual void OnAttempt(const AttemptReport& /*attempt*/) {}
};

class KittingTask {
 public:
  /// Everything passed must outlive the task.
  KittingTask(const CellDescription& cell, const StrategyParams& params, TaskHardware hw,
              Perception& perception, Motion& motion);

  /// The whole strategy once: overviews, matching, every object in a random order from `rng`
  /// (with place_lowest_first sorted by how far it will stand out of the plate).
  TaskReport Run(Rng& rng, TaskObserver* observer = nullptr);

 private:
  struct Held;
  enum class Move { kOk, kPlanner, kArm };
  Move MoveFree(const Pose& X_WF, AttemptReport* a, const std::string& stage);
  Move MoveLine(const Pose& X_WF, AttemptReport* a, const std::string& stage);
  Move Execute(const MotionPlan& plan, AttemptReport* a, const std::string& stage);
  PosedFrame Look(const std::string& step);
  std::optional<Blob> Nearest(const std::vector<Blob>& blobs, const Eigen::Vector2d& p) const;
  bool Close();
  // Opens the hand. `in_box`: letting go of a part over its pocket, where the parts placed before
  // stand close around and the fingers' sweep (not only where they end) may reach them: only
  // box_release_margin counts beyond the contact, when placed_as_obstacles is on.
  void Open(bool in_box = false);
  // insert_depth_m: the held part, over its pocket with its bottom at plate_z (the plate top),
  // lowered into it by up to that depth, less where the fingers would meet a placed part.
  // `extra_m`: how much higher than fingertip_clearance_m over the part's bottom the fingers hold
  // it (a grasp raised by max_grasp_raise_m): that much deeper, within the pocket's `depth_m`.
  Move Insert(const Eigen::Vector2d& xy, double yaw, double plate_z, double extra_m,
              double depth_m, AttemptReport* a);
  // max_grasp_raise_m: how much higher than the tool point z a release at (xy, yaw) would have
  // to let go for its fingers, at the last grasp's closing opened to the box release, to clear
  // the placed parts: 0, 2 mm, ... up to `max` (more than `max` when none clears).
  double PredictReleaseRaise(const Eigen::Vector2d& xy, double yaw, double z, double max);
  // With check_hold: true if at least two fingers report contact (gDT 2); else the attempt is
  // marked grasp lost at `stage` and false returned.
  bool StillHolding(AttemptReport& a, const std::string& stage);
  // Where a release over a pocket opens to: box_release_margin counts beyond the contact.
  int BoxReleasePosition() const;
  /// The finger position the hand opens to from now on, and the reaches that go with it.
  void SetOpening(int position);
  /// Preshape (improved): the widest opening, and finger A's side (*yaw or *yaw + pi), whose
  /// grasp and approach poses above `target` are free with the target itself an obstacle.
  // True when an opening (and finger side) clears the perceived scene (or preshape is off).
  bool ChooseOpening(int obj, const Blob& target, double support_z, const Eigen::Vector2d& xy,
                     double* yaw);
  double CurrentYaw();
  /// Tool point height that keeps the open fingertips approach_height_m over a top at top_z.
  double AboveToolZ(double top_z) const;
  /// Tool point height of a grasp: the closing fingertips fingertip_clearance_m over support_z.
  double GraspToolZ(double support_z) const;
  void Attempt(int object, AttemptReport& a);
  /// Switches the gripper (and the planner's model of it) to `mode` unless it is in it: the
  /// scissor axis moves with the hand open, mode_change_s of waiting.
  void UseMode(hw::GripperMode mode);
  hw::GripperMode BaseMode() const;
  void SetObstacles(int skip_object, std::optional<PerceivedObstacle> extra = std::nullopt);
  /// When the perceived scene says the hand's current pose collides: straight up to the transit
  /// height with the scene set aside (the way it came down). False when that is not possible.
  bool Escape(AttemptReport* a);
  /// A straight line with the perceived scene set aside for it (then restored): Escape's, and a
  /// lift from a start the scene blocks.
  MotionPlan PlanLineSceneAside(const robot::JointVector& q, const Pose& X_WF);

  const CellDescription& cell_;
  StrategyParams p_;
  TaskHardware hw_;
  Perception& perception_;
  Motion& motion_;
  TaskObserver* observer_ = nullptr;
  TaskReport report_;
  std::vector<bool> placed_;
  // What the camera saw standing out of the box where earlier attempts put their parts (a part
  // taller than its pocket is deep stands proud of the plate): obstacles for the later attempts,
  // whose open fingers would otherwise knock it out of its pocket.
  std::vector<PerceivedObstacle> in_box_;
  bool hide_in_box_ = false;  // SetObstacles leaves in_box_ out (a descent past them)
  double reach_open_ = 0.0, reach_close_ = 0.0;  // fingers beyond the tool point (Motion)
  int opening_ = 0;                              // finger position the hand opens to
  std::optional<hw::GripperMode> mode_;          // the gripper's mode, once set
  int contact_position_ = -1;                    // where the last close stopped (counts)
  int last_contact_ = -1;                        //   the same, kept after the release
  bool narrow_release_ = false;                  // the hand was last opened only just free
  int hand_position_ = 0;                        // where Open() last put the fingers (counts)
  int obstacle_skip_ = -1;                       // the last SetObstacles arguments
  std::optional<PerceivedObstacle> obstacle_extra_;
  Rng planner_rng_{0};
};

}  // namespace kittwin::task
