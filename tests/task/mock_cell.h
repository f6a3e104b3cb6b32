// TEST ONLY: a hand-written fake cell for the kitting task: a tiny 2D world of rectangular parts
// and pockets, an arm that reaches any trajectory end at once (the end pose is looked up from the
// fake planner's registry), a gripper that grasps what is between its fingers, a camera whose
// frames carry only a pose, and a perception that reads the fake world in view. Scripted slips
// and release errors let tests check how the strategy reacts. Nothing here is physics.
#pragma once

#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "hw/arm.h"
#include "hw/gripper.h"
#include "hw/rgbd_camera.h"
#include "task/cell_description.h"
#include "task/motion.h"
#include "task/perception.h"
#include "task/task_geometry.h"

namespace kittwin::task::testing {

inline double WrapPi(double a) { return std::remainder(a, 2 * M_PI); }
inline double WrapHalfPi(double a) { return std::remainder(a, M_PI); }

struct FakeWorld {
  struct Obj {
    Eigen::Vector2d xy = Eigen::Vector2d::Zero();
    double yaw = 0;
    Eigen::Vector2d size{0.06, 0.03};  // rectangle, x along its yaw
    double height = 0.03;
    double z = 0;  // bottom
    bool held = false;
    Eigen::Vector2d offset_T = Eigen::Vector2d::Zero();  // centroid in the tool frame (xy)
    double yaw_T = 0;                                    // yaw relative to the tool
    int closings = 0;
    double below_tool = 0;  // its bottom below the tool point while held
  };
  struct Pocket {
    Eigen::Vector2d xy = Eigen::Vector2d::Zero();
    double yaw = 0;
    Eigen::Vector2d size{0.0645, 0.0345};
    int part = -1;
    double depth = -1;  // < 0: pocket_depth
  };
  std::vector<Obj> objects;
  std::vector<Pocket> pockets;
  double table_z = 0;
  double box_top_z = 0.03;
  double pocket_depth = 0.015;
  double DepthOf(const Pocket& p) const { return p.depth >= 0 ? p.depth : pocket_depth; }
  // Scripted disturbances: world-frame shift of object i at its n-th closing (1-based).
  std::map<std::pair<int, int>, Eigen::Vector2d> slip_at_closing;
  std::map<std::pair<int, int>, double> turn_at_closing;  // ... and its turn (rad)
  // World-frame error added to object i at its n-th release over a pocket.
  std::map<std::pair<int, int>, Eigen::Vector2d> release_error;
  std::map<int, int> releases;
  std::vector<double> box_release_bottoms;  // the held part's bottom at each release over the box
  std::map<int, double> last_grasp_below_tool;  // object: its bottom below the tool, last closing
  std::vector<int> never_grasp;  // objects the fingers slide off
  // Object i falls out of the hand where it was grasped at the first motion after its n-th
  // closing (the fingers then close on past it).
  std::set<std::pair<int, int>> drop_after_closing;
  bool AnyHeld() const {
    for (const Obj& o : objects)
      if (o.held) return true;
    return false;
  }
  Pose X_WT = Pose::Identity();  // the tool point, kept up to date by the arm

  std::vector<Eigen::Vector2d> Outline(const Eigen::Vector2d& xy, double yaw,
                                       const Eigen::Vector2d& size) const {
    std::vector<Eigen::Vector2d> out;
    const Eigen::Rotation2Dd R(yaw);
    for (auto [sx, sy] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
      out.push_back(xy + R * Eigen::Vector2d(sx * size.x() / 2, sy * size.y() / 2));
    }
    return out;
  }
  double ToolYaw() const {
    return Yaw(X_WT);
  }
  Eigen::Vector2d ToolXy() const { return X_WT.translation().head<2>(); }
  // Held objects follow the tool.
  void Follow() {
    for (size_t i = 0; i < objects.size(); ++i) {
      Obj& o = objects[i];
      if (!o.held) continue;
      if (drop_after_closing.erase({static_cast<int>(i), o.closings}) > 0) {
        o.held = false;
        o.z = table_z;
        continue;
      }
      o.xy = ToolXy() + Eigen::Rotation2Dd(ToolYaw()) * o.offset_T;
      o.yaw = ToolYaw() + o.yaw_T;
    }
  }
  bool Close() {
    for (size_t i = 0; i < objects.size(); ++i) {
      Obj& o = objects[i];
      const Eigen::Vector2d local = Eigen::Rotation2Dd(-o.yaw) * (ToolXy() - o.xy);
      const double tool_z = X_WT.translation().z();
      if (std::abs(local.x()) > o.size.x() / 2 || std::abs(local.y()) > o.size.y() / 2) continue;
      if (tool_z > o.z + o.height || tool_z < o.z) continue;
      ++o.closings;
      if (auto it = slip_at_closing.find({static_cast<int>(i), o.closings});
          it != slip_at_closing.end()) {
        o.xy += it->second;
      }
      if (auto it = turn_at_closing.find({static_cast<int>(i), o.closings});
          it != turn_at_closing.end()) {
        o.yaw += it->second;
      }
      if (std::find(never_grasp.begin(), never_grasp.end(), static_cast<int>(i)) !=
          never_grasp.end()) {
        return false;
      }
      o.held = true;
      o.below_tool = tool_z - o.z;
      last_grasp_below_tool[static_cast<int>(i)] = o.below_tool;
      o.offset_T = Eigen::Rotation2Dd(-ToolYaw()) * (o.xy - ToolXy());
      o.yaw_T = o.yaw - ToolYaw();
      return true;
    }
    return false;
  }
  void Open() {
    for (size_t i = 0; i < objects.size(); ++i) {
      Obj& o = objects[i];
      if (!o.held) continue;
      o.held = false;
      // Released over a pocket it fits (centre within 2 mm, angle within 0.03 rad): it drops in.
      bool over_box = false;
      for (const Pocket& p : pockets) {
        if ((p.xy - o.xy).norm() < 0.03) over_box = true;
      }
      if (over_box) {
        box_release_bottoms.push_back(X_WT.translation().z() - o.below_tool);
        const int n = ++releases[static_cast<int>(i)];
        if (auto it = release_error.find({static_cast<int>(i), n}); it != release_error.end()) {
          o.xy += it->second;
        }
      }
      o.z = table_z;
      for (const Pocket& p : pockets) {
        if ((p.xy - o.xy).norm() < 0.03) {
          o.z = ((p.xy - o.xy).norm() < 0.002 && std::abs(WrapHalfPi(p.yaw - o.yaw)) < 0.03)
                    ? box_top_z - DepthOf(p)
                    : box_top_z;
        }
      }
    }
  }
  // Error of object i in pocket p: centroid distance and yaw (mod pi).
  double PositionError(int i, int p) const { return (objects[i].xy - pockets[p].xy).norm(); }
  double AngleError(int i, int p) const { return WrapHalfPi(objects[i].yaw - pockets[p].yaw); }
};

// Trajectories carry an index in q[0]; the registry maps it to the flange pose it ends at.
struct PoseRegistry {
  std::vector<Pose> X_WF;
  robot::JointVector Add(const Pose& X) {
    X_WF.push_back(X);
    robot::JointVector q = robot::JointVector::Zero();
    q[0] = static_cast<double>(X_WF.size() - 1);
    return q;
  }
};

class MockArm : public hw::Arm {
 public:
  MockArm(FakeWorld& w, PoseRegistry& reg, Pose X_FT) : w_(w), reg_(reg), X_FT_(X_FT) {
    q_ = reg_.Add(FlangeForTool({0.5, 0.0, 0.5}, 0.0, X_FT_));
    Update();
  }
  int executed = 0;

 protected:
  hw::ArmState DoGetState() override {
    hw::ArmState s;
    s.q = q_;
    s.X_BF = reg_.X_WF.at(static_cast<size_t>(q_[0]));
    s.ready = true;
    return s;
  }
  hw::MotionResult DoExecute(const robot::JointTrajectory& t) override {
    q_ = t.q.back();
    ++executed;
    Update();
    return {};
  }
  void DoStop() override {}

 private:
  void Update() {
    w_.X_WT = reg_.X_WF.at(static_cast<size_t>(q_[0])) * X_FT_;
    w_.Follow();
  }
  FakeWorld& w_;
  PoseRegistry& reg_;
  Pose X_FT_;
  robot::JointVector q_;
};

class MockGripper : public hw::Gripper {
 public:
  explicit MockGripper(FakeWorld& w) : w_(w) {}
  int closings = 0;
  std::vector<hw::GripperMode> modes_at_closing;
  std::vector<int> commands;       // every commanded position, in order
  uint8_t contact_position = 120;  // where the fingers stop on a part (gPO)

 protected:
  bool DoActivate(double) override {
    st_.gACT = true;
    st_.gIMC = 3;
    return true;
  }
  void DoSetMode(hw::GripperMode m) override { st_.gMOD = static_cast<uint8_t>(m); }
  void DoCommand(uint8_t position, uint8_t, uint8_t) override {
    target_ = position;
    commands.push_back(position);
  }
  hw::GripperStatus DoGetStatus() override {
    if (st_.gSTA == 2 && !w_.AnyHeld()) {  // the part fell out: the fingers closed on
      for (int i = 0; i < 3; ++i) st_.gDT[i] = 3;
      st_.gSTA = 3;
    }
    return st_;
  }
  hw::GripperStatus DoWaitForMotion(double) override {
    if (target_ > 200) {  // a closing command (opening and pre-shaping are below)
      ++closings;
      modes_at_closing.push_back(static_cast<hw::GripperMode>(st_.gMOD));
      const bool held = w_.Close();
      for (int i = 0; i < 3; ++i) {
        st_.gDT[i] = held ? 2 : 3;
        st_.gPO[i] = held ? contact_position : target_;
      }
      st_.gSTA = held ? 2 : 3;
    } else {
      w_.Open();
      for (int i = 0; i < 3; ++i) st_.gDT[i] = 3;
      st_.gSTA = 3;
    }
    return st_;
  }

 private:
  FakeWorld& w_;
  hw::GripperStatus st_;
  uint8_t target_ = 0;
};

class MockCamera : public hw::RgbdCamera {
 public:
  int captures = 0;

 protected:
  CameraIntrinsics DoIntrinsics() override { return {}; }
  DepthFrame DoCapture() override {
    ++captures;
    DepthFrame f;
    f.timestamp_us = captures;
    return f;
  }
};

class MockClock : public hw::Clock {
 public:
  void Sleep(double s) override { t_ += s; }
  double Now() const override { return t_; }

 private:
  double t_ = 0;
};

// Sees what lies within 0.35 m of the point below the camera; exact measurements.
class MockPerception : public Perception {
 public:
  explicit MockPerception(FakeWorld& w) : w_(w) {}
  std::optional<bool> last_global;
  std::optional<bool> last_robust;
  int ids = 0;
  // Object `hidden` is not seen by the next `hide_looks` looks from straight above it (the arm
  // in the view); the camera's yaw of each of those looks is kept.
  int hidden = -1, hide_looks = 0;
  std::vector<double> hidden_yaws;

  std::vector<Blob> Objects(const PosedFrame& f) override {
    std::vector<Blob> out;
    const Eigen::Vector2d c = f.X_WC.translation().head<2>();
    for (size_t i = 0; i < w_.objects.size(); ++i) {
      const auto& o = w_.objects[i];
      if (o.held || (o.xy - c).norm() > 0.35) continue;
      if (static_cast<int>(i) == hidden && hide_looks > 0 && (o.xy - c).norm() < 0.02) {
        --hide_looks;
        const Eigen::Matrix3d& R = f.X_WC.linear();
        hidden_yaws.push_back(Yaw(R));
        continue;
      }
      Blob b;
      b.outline_W = w_.Outline(o.xy, o.yaw, o.size);
      b.centroid_W = o.xy;
      b.area_m2 = o.size.x() * o.size.y();
      b.top_z_W = o.z + o.height;
      b.step_m = o.height;
      b.id = ids++;
      yaw_[b.id] = o.yaw;
      out.push_back(b);
    }
    return out;
  }
  std::vector<Blob> Holes(const PosedFrame& f) override {
    std::vector<Blob> out;
    const Eigen::Vector2d c = f.X_WC.translation().head<2>();
    for (const auto& p : w_.pockets) {
      if ((p.xy - c).norm() > 0.35) continue;
      Blob b;
      b.outline_W = w_.Outline(p.xy, p.yaw, p.size);
      b.centroid_W = p.xy;
      b.area_m2 = p.size.x() * p.size.y();
      b.top_z_W = w_.box_top_z;
      b.step_m = -w_.DepthOf(p);
      b.id = ids++;
      yaw_[b.id] = p.yaw;
      out.push_back(b);
    }
    return out;
  }
  std::vector<int> Match(const std::vector<Blob>& objects, const std::vector<Blob>& holes,
                         bool global) override {
    last_global = global;
    // By the rectangles' sides: a hole is its object grown by 4.5 mm.
    auto sides = [](const Blob& b) {
      Eigen::Vector2d s((b.outline_W[1] - b.outline_W[0]).norm(),
                        (b.outline_W[2] - b.outline_W[1]).norm());
      if (s.x() < s.y()) std::swap(s.x(), s.y());
      return s;
    };
    std::vector<int> out(objects.size(), -1);
    std::vector<bool> used(holes.size(), false);
    for (size_t i = 0; i < objects.size(); ++i) {
      double best = 0.003;
      for (size_t j = 0; j < holes.size(); ++j) {
        const double r =
            (sides(holes[j]) - sides(objects[i]) - Eigen::Vector2d(0.0045, 0.0045)).norm();
        if (!used[j] && r < best) best = r, out[i] = static_cast<int>(j);
      }
      if (out[i] >= 0) used[out[i]] = true;
    }
    return out;
  }
  std::optional<double> PrincipalAngle(const Blob& b) override { return WrapHalfPi(yaw_.at(b.id)); }
  double HoleRotation(const Blob& object, const Blob& hole, bool robust) override {
    last_robust = robust;
    return WrapHalfPi(yaw_.at(hole.id) - yaw_.at(object.id));
  }

 private:
  FakeWorld& w_;
  std::map<int, double> yaw_;
};

// Plans anything (the registry remembers the end pose); scripted failures by call number.
class MockMotion : public Motion {
 public:
  explicit MockMotion(PoseRegistry& reg) : reg_(reg) {}
  std::vector<int> fail_plan_calls;   // 1-based PlanTo calls that fail
  std::vector<int> fail_check_calls;  // 1-based Check calls on PlanTo trajectories that fail
  int plan_calls = 0, line_calls = 0, check_calls = 0;
  std::vector<uint64_t> seeds;
  size_t obstacles = 0;
  bool held = false;

  MotionPlan PlanTo(const robot::JointVector& q, const Pose& X_WF, uint64_t seed) override {
    ++plan_calls;
    seeds.push_back(seed);
    if (std::find(fail_plan_calls.begin(), fail_plan_calls.end(), plan_calls) !=
        fail_plan_calls.end()) {
      return {PlanOutcome::kNoPath, {}, "scripted failure"};
    }
    MotionPlan p = Plan(q, X_WF);
    free_ends.push_back(p.trajectory.q.back()[0]);
    return p;
  }
  std::vector<double> free_ends;
  // Straight descents that end below this y (in the box area) collide with any placed part.
  std::optional<double> placed_block_lines_below_y;
  std::function<bool(const Pose&)> line_blocked;  // lines ending where it says so fail
  MotionPlan PlanLine(const robot::JointVector& q, const Pose& X_WF) override {
    ++line_calls;
    const size_t from = static_cast<size_t>(q[0]);
    const bool down = from < reg_.X_WF.size() &&
                      X_WF.translation().z() < reg_.X_WF[from].translation().z() - 1e-6;
    if (line_blocked && line_blocked(X_WF)) return {PlanOutcome::kNoPath, {}, "scripted block"};
    if (placed_block_lines_below_y && down &&
        X_WF.translation().y() < *placed_block_lines_below_y)
      for (const std::string& n : current_obstacles)
        if (n.rfind("placed_", 0) == 0)
          return {PlanOutcome::kNoPath, {}, "collision [" + n + " x gripper]"};
    return Plan(q, X_WF);
  }
  bool Check(const robot::JointTrajectory& t) override {
    if (std::find(free_ends.begin(), free_ends.end(), t.q.back()[0]) == free_ends.end())
      return true;
    ++check_calls;
    return std::find(fail_check_calls.begin(), fail_check_calls.end(), check_calls) ==
           fail_check_calls.end();
  }
  void SetObstacles(const std::vector<PerceivedObstacle>& o) override {
    obstacles = o.size();
    current_obstacles.clear();
    for (const auto& x : o) obstacle_names.insert(x.name), current_obstacles.insert(x.name);
  }
  std::set<std::string> current_obstacles;  // the names last set
  std::set<std::string> obstacle_names;  // every obstacle name ever set
  void SetHeld(const std::optional<PerceivedObstacle>& h, const Pose&) override {
    held = h.has_value();
  }
  void SetFingerPosition(int position) override { finger_positions.push_back(position); }
  void SetFingerMode(robot::GripperMode mode) override { finger_modes.push_back(mode); }
  double FingerReach(int, int) override { return 0.0; }  // the fake's fingers end at the tool point
  // The fake's pads: 30 mm square, B and C 72 mm apart (pinch: 34 mm), 100 mm between the faces
  // (so improved pinches a part shorter than 72 mm along its axis and holds a raised grasp 15 mm).
  std::optional<robot::FingerPads> FingerPads(int, robot::GripperMode mode) override {
    const double bc = mode == robot::GripperMode::kPinch ? 0.017 : 0.036;
    robot::FingerPads p;
    p.a = {{0.05, -0.015, 0.0}, {0.068, 0.015, 0.03}};
    p.b = {{-0.068, bc - 0.015, 0.0}, {-0.05, bc + 0.015, 0.03}};
    p.c = {{-0.068, -bc - 0.015, 0.0}, {-0.05, -bc + 0.015, 0.03}};
    return p;
  }
  // IsFree's answer (default: every pose is free); current_obstacles says what it is checked with.
  std::function<bool(const Pose&)> free_pose;
  bool IsFree(const Pose& X_WF) override { return !free_pose || free_pose(X_WF); }
  std::vector<int> finger_positions;
  std::vector<robot::GripperMode> finger_modes;

 private:
  MotionPlan Plan(const robot::JointVector& q, const Pose& X_WF) {
    MotionPlan p;
    p.outcome = PlanOutcome::kSolved;
    p.trajectory.t_s = {0.0, 1.0};
    p.trajectory.q = {q, reg_.Add(X_WF)};
    p.trajectory.qd = {robot::JointVector::Zero(), robot::JointVector::Zero()};
    return p;
  }
  PoseRegistry& reg_;
};

}  // namespace kittwin::task::testing
