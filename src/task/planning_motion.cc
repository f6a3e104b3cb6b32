#include "task/planning_motion.h"

#include "common/error.h"
#include "robot/gripper_geometry.h"
#include "robot/gripper_kinematics.h"
#include "robot/urdf_loader.h"

namespace kittwin::task {

namespace {

PlanOutcome FromStatus(planning::PlanStatus s) {
  switch (s) {
    case planning::PlanStatus::kSolved:
      return PlanOutcome::kSolved;
    case planning::PlanStatus::kNoPath:
      return PlanOutcome::kNoPath;
    case planning::PlanStatus::kInvalidStart:
      return PlanOutcome::kInvalidStart;
    case planning::PlanStatus::kInvalidGoal:
      return PlanOutcome::kInvalidGoal;
    case planning::PlanStatus::kIkFailed:
      return PlanOutcome::kIkFailed;
  }
  return PlanOutcome::kNoPath;
}

geometry::Ring Ccw(std::vector<Eigen::Vector2d> ring) {
  double a = 0;
  for (size_t i = 0; i < ring.size(); ++i) {
    const auto& p = ring[i];
    const auto& q = ring[(i + 1) % ring.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  if (a < 0) std::reverse(ring.begin(), ring.end());
  return ring;
}

}  // namespace

// The real cell's caps (CellDescription): joint and flange speed in the timing, with 2 % left
// for the backend's 125 Hz resampling, and the flange box as a condition on a valid state.
void PlanningMotion::ApplyCellCaps(planning::CollisionSceneOptions* opt) {
  constexpr double kMargin = 0.98;
  if (cell_.max_joint_speed_rad_s > 0) {
    timing_.max_velocity =
        timing_.max_velocity.cwiseMin(robot::JointVector::Constant(kMargin * cell_.max_joint_speed_rad_s));
  }
  if (cell_.max_flange_speed_m_s > 0) {
    timing_.max_flange_speed_m_s = kMargin * cell_.max_flange_speed_m_s;
    timing_.flange_position = [this](const robot::JointVector& q) {
      return Eigen::Vector3d(kin_.Forward(q).translation());
    };
  }
  if (cell_.flange_box_B) {
    const auto box = *cell_.flange_box_B;
    opt->state_filter = [this, box](const robot::JointVector& q) {
      const Eigen::Vector3d p = kin_.Forward(q).translation();
      return (p.array() >= box.first.array()).all() && (p.array() <= box.second.array()).all();
    };
  }
}

PlanningMotion::PlanningMotion(const CellDescription& cell) : cell_(cell) {
  arm_ = robot::LoadUrdf(cell.arm_urdf);
  gripper_ = robot::LoadUrdf(cell.gripper_urdf);
  planning::CollisionSceneOptions opt;
  opt.X_WR = cell.X_WR;
  opt.gripper_joints = robot::GripperJointsAt(0, robot::GripperMode::kBasic).Named();
  const ParamSet& p = cell.planning;
  opt.link_padding_m = p.Double("link_padding_m", opt.link_padding_m, 0.0, 0.1);
  obstacle_margin_m_ = p.Double("obstacle_margin_m", obstacle_margin_m_, 0.0, 0.1);
  const planning::PlannerParams planner_params = planning::PlannerParams::FromParams(p);
  cartesian_ = planning::CartesianParams::FromParams(p);
  timing_ = planning::TimingParams::FromParams(p);
  p.RejectUnknown();
  ApplyCellCaps(&opt);
  scene_ = std::make_unique<planning::CollisionScene>(arm_, &gripper_, opt);
  // The table from the cell description: a box below its top face.
  if (cell.table_size_m.z() > 0) {
    Pose X_WB = cell.X_WT;
    X_WB.translation() -= X_WB.linear() * Eigen::Vector3d(0, 0, cell.table_size_m.z() / 2);
    scene_->AddBox({"table", cell.table_size_m, X_WB});
    scene_->SetAllowed("base_link", "table", true);
  }
  planner_ = std::make_unique<planning::Planner>(scene_.get(), planner_params);
}

PlanningMotion::~PlanningMotion() = default;

MotionPlan PlanningMotion::PlanTo(const robot::JointVector& q_start, const Pose& X_WF,
                                  uint64_t seed) {
  const planning::PlanResult r = planner_->PlanToPose(q_start, X_WF, kin_, seed);
  MotionPlan m;
  m.outcome = FromStatus(r.status);
  m.message = r.message;
  if (r.status == planning::PlanStatus::kInvalidGoal ||
      r.status == planning::PlanStatus::kInvalidStart) {
    // Name what collides, for the attempt's note.
    const auto q = r.status == planning::PlanStatus::kInvalidStart
                       ? std::optional<robot::JointVector>(q_start)
                       : kin_.InverseNearest(cell_.X_WR.inverse() * X_WF, q_start);
    if (q) {
      for (const auto& [a, b] : scene_->Collisions(*q)) m.message += " [" + a + " x " + b + "]";
    }
  }
  if (m.ok()) m.trajectory = planning::TimeParameterize(r.path, timing_);
  return m;
}

MotionPlan PlanningMotion::PlanLine(const robot::JointVector& q_start, const Pose& X_WF) {
  // Near the table and in the box the part in the hand touches them by design.
  if (has_held_) {
    scene_->SetAllowed("held", "table", true);
    scene_->SetAllowed("held", "box", true);
  }
  const planning::CartesianResult r = planning::PlanCartesian(
      scene_.get(), kin_, q_start, X_WF * cell_.X_FT, cell_.X_FT, cartesian_);
  MotionPlan m;
  m.outcome = FromStatus(r.status);
  m.message = r.message;
  if (!m.ok() && r.colliding) {
    for (const auto& [a, b] : scene_->Collisions(*r.colliding))
      m.message += " [" + a + " x " + b + "]";
  }
  if (has_held_) {
    scene_->SetAllowed("held", "table", false);
    scene_->SetAllowed("held", "box", false);
  }
  if (m.ok()) m.trajectory = planning::TimeParameterize(r.path, timing_);
  return m;
}

bool PlanningMotion::Check(const robot::JointTrajectory& trajectory) {
  if (trajectory.q.size() < 2) return true;
  // The start may touch what the hand holds or stands on (a lift begins in contact).
  std::vector<robot::JointVector> path(trajectory.q.begin() + 1, trajectory.q.end());
  return scene_->IsPathValid(path);
}

void PlanningMotion::SetObstacles(const std::vector<PerceivedObstacle>& obstacles) {
  for (const auto& n : obstacle_names_) scene_->Remove(n);
  obstacle_names_.clear();
  for (const PerceivedObstacle& o : obstacles) {
    if (o.outline_W.size() < 3 || o.z_max_m <= o.z_min_m) continue;
    planning::ExtrudedObstacle e;
    e.name = o.name;
    e.outline.outer = Ccw(o.outline_W);
    e.z_min_m = o.z_min_m;
    e.z_max_m = o.z_max_m;
    e.margin_m = o.margin_m >= 0 ? o.margin_m : obstacle_margin_m_;
    scene_->AddObstacle(e);
    obstacle_names_.push_back(o.name);
  }
}

void PlanningMotion::SetFingerPosition(int position) {
  finger_position_ = position;
  scene_->SetGripperJoints(robot::GripperJointsAt(position, mode_).Named());
}

void PlanningMotion::SetFingerMode(robot::GripperMode mode) {
  mode_ = mode;
  SetFingerPosition(finger_position_);
}

bool PlanningMotion::IsFree(const Pose& X_WF) {
  for (const robot::JointVector& q : kin_.InverseAll(cell_.X_WR.inverse() * X_WF))
    if (scene_->IsValid(q)) return true;
  return false;
}

double PlanningMotion::FingerReach(int from, int to) {
  const auto key = std::make_tuple(mode_, from, to);
  if (auto it = reach_.find(key); it != reach_.end()) return it->second;
  return reach_[key] = robot::FingerEnvelopeOf(gripper_, from, to, mode_).reach_m;
}

std::optional<robot::FingerPads> PlanningMotion::FingerPads(int position,
                                                            robot::GripperMode mode) {
  return robot::FingerPadsOf(gripper_, position, mode);
}

void PlanningMotion::SetHeld(const std::optional<PerceivedObstacle>& held, const Pose& X_WF) {
  if (!held || held->outline_W.size() < 3 || held->z_max_m <= held->z_min_m) {
    scene_->ClearHeldObject();
    has_held_ = false;
    return;
  }
  // The outline in the flange frame: F z points down, so W heights become F depths.
  const Pose X_FW = X_WF.inverse();
  std::vector<Eigen::Vector2d> ring;
  for (const auto& p : held->outline_W) {
    ring.push_back((X_FW * Eigen::Vector3d(p.x(), p.y(), held->z_min_m)).head<2>());
  }
  const double z_top_F =
      (X_FW * Eigen::Vector3d(held->outline_W[0].x(), held->outline_W[0].y(), held->z_max_m)).z();
  const double z_bottom_F =
      (X_FW * Eigen::Vector3d(held->outline_W[0].x(), held->outline_W[0].y(), held->z_min_m)).z();
  planning::ExtrudedObstacle e;
  e.name = "held";
  e.outline.outer = Ccw(ring);
  e.z_min_m = std::min(z_top_F, z_bottom_F);
  e.z_max_m = std::max(z_top_F, z_bottom_F);
  e.margin_m = obstacle_margin_m_;
  scene_->SetHeldObject(e);
  has_held_ = true;
}

}  // namespace kittwin::task
