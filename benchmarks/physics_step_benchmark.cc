// Cost of one physics step of the cell (all parts, box, table, UR10 + gripper) at rest and while
// the gripper squeezes a part, and the real-time factor while carrying a part at 1 m/s and while
// the empty hand moves through free space (physics.free_motion on: argument 1, off: 0).
// Uses scenes/paper_cell.yaml when present, else the physics tests' own three-part scene.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "../tests/sim/sim_test_util.h"
#include "../tests/physics/physics_test_util.h"
#include "sim/sim_cell.h"
#include "geometry/polygon_ops.h"
#include "scene/layout.h"

namespace kittwin {
namespace {

using sim::testing::DownTool;

const scene::Scene& Scene() {
  static const scene::Scene s = physics::testing::TestScene();
  return s;
}

// A layout of the scene (SampleLayout with the scene's seed); with `all_parts` false only part 0.
scene::Layout BenchLayout() {
  const scene::Scene& s = Scene();
  Rng rng(s.seed);
  return scene::SampleLayout(s, rng);
}

std::unique_ptr<sim::SimCell> MakeCell(bool all_parts, bool free_motion = true) {
  const scene::Scene& s = Scene();
  physics::WorldOptions o = physics::WorldOptions::FromParams(s.physics);
  o.free_motion = free_motion;
  if (!all_parts) o.only_parts = {0};
  return std::make_unique<sim::SimCell>(s, BenchLayout(), sim::testing::ArmModel(),
                                            sim::testing::GripperModel(), o);
}

struct Grasp {
  std::unique_ptr<sim::SimCell> cell;
  robot::Ur10Kinematics kin;
  Pose X_FT = robot::ToolPointInFlange();
  Pose X_WR;
  hw::MotionResult MoveTo(const Pose& X1, double v, double a) {
    const robot::JointVector q0 = cell->arm().JointPositions();
    auto tr = sim::testing::LineTrajectory(kin, X_WR, X_FT, q0,
                                               X_WR * kin.ForwardTool(q0, X_FT), X1, v, a);
    if (!tr) return {hw::MotionStatus::kRejected, "IK"};
    return cell->arm().Execute(*tr);
  }
};

// The IK solution for the tool at X_WT nearest the home configuration with every arm frame 0.1 m
// or more above the table's plane.
std::optional<robot::JointVector> IkAbove(const Grasp& g, const Pose& X_WT) {
  std::optional<robot::JointVector> q;
  for (const auto& sol : g.kin.InverseAllTool(g.X_WR.inverse() * X_WT, g.X_FT)) {
    bool above = true;
    for (const Pose& X : g.kin.ForwardAll(sol)) above = above && X.translation().z() > 0.1;
    if (above && (!q || (sol - sim::DefaultHomeConfiguration()).norm() <
                            (*q - sim::DefaultHomeConfiguration()).norm()))
      q = sol;
  }
  return q;
}

// Grasps part 0 from above across its PCA axis and lifts it 20 cm (as sim_gripper_test does).
Grasp GraspPart0(bool all_parts) {
  Grasp g;
  g.cell = MakeCell(all_parts);
  g.X_WR = g.cell->world().LinkPose(0);
  const scene::Scene& s = Scene();
  const auto axes = geometry::ComputePrincipalAxes(s.parts[0].footprint);
  const Pose X_WP = BenchLayout().X_WP[0];
  const double yaw = Yaw(X_WP);
  const double dir = yaw + axes.major_angle_rad + M_PI / 2;
  const Eigen::Vector3d c = X_WP * Eigen::Vector3d(axes.centroid.x(), axes.centroid.y(), 0);
  Pose X_above = DownTool(Eigen::Vector3d(c.x(), c.y(), s.table_top_z() + 0.3), dir);
  const std::optional<robot::JointVector> q = IkAbove(g, X_above);
  g.cell->arm().ResetTo(*q);
  g.cell->clock().Sleep(0.2);
  Pose X_grasp = X_above;
  X_grasp.translation().z() = s.table_top_z() + 0.089;
  g.MoveTo(X_grasp, 0.25, 1.0);
  g.cell->gripper().Command(255, 128, 128);
  g.cell->gripper().WaitForMotion(5.0);
  g.cell->clock().Sleep(0.3);
  X_grasp.translation().z() += 0.2;
  g.MoveTo(X_grasp, 0.5, 2.0);
  return g;
}

void BM_StepCellAtRest(benchmark::State& state) {
  auto cell = MakeCell(true);
  cell->clock().Sleep(3.0);  // everything settles (resting parts deactivate)
  for (auto _ : state) cell->clock().Step();
  state.counters["parts"] = static_cast<double>(Scene().parts.size());
}
BENCHMARK(BM_StepCellAtRest)->Unit(benchmark::kMicrosecond);

void BM_StepCellHoldingAPart(benchmark::State& state) {
  Grasp g = GraspPart0(true);
  for (auto _ : state) g.cell->clock().Step();
}
BENCHMARK(BM_StepCellHoldingAPart)->Unit(benchmark::kMicrosecond);

// One benchmark iteration per leg: the tool 50 cm along y from X at 1 m/s, then back; the
// counter real_time_factor is simulated seconds per wall second over the legs.
void MoveLegs(benchmark::State& state, Grasp& g, const Pose& X) {
  double sim_s = 0.0, wall_s = 0.0;
  int leg = 0;
  for (auto _ : state) {
    Pose X1 = X;
    X1.translation().y() += (leg++ % 2 == 0) ? 0.5 : 0.0;
    const double t0 = g.cell->clock().Now();
    const auto w0 = std::chrono::steady_clock::now();
    g.MoveTo(X1, 1.0, 4.0);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    sim_s += g.cell->clock().Now() - t0;
  }
  state.counters["real_time_factor"] = sim_s / wall_s;
}

// Simulated seconds per wall second while carrying the held part 50 cm at 1 m/s (and back).
void BM_RealTimeFactorCarrying(benchmark::State& state) {
  Grasp g = GraspPart0(true);
  MoveLegs(state, g, g.X_WR * g.kin.ForwardTool(g.cell->arm().JointPositions(), g.X_FT));
}
BENCHMARK(BM_RealTimeFactorCarrying)->Unit(benchmark::kMillisecond)->Iterations(6);

// Simulated seconds per wall second while the open hand goes 50 cm over the parts at 1 m/s (and
// back), 0.3 m above the table: the robot touches nothing.
void BM_RealTimeFactorFreeMotion(benchmark::State& state) {
  Grasp g;
  g.cell = MakeCell(true, state.range(0) != 0);
  g.X_WR = g.cell->world().LinkPose(0);
  const scene::Scene& s = Scene();
  const Pose X_start = DownTool(Eigen::Vector3d(0.6, -0.25, s.table_top_z() + 0.3), 0.0);
  const std::optional<robot::JointVector> q = IkAbove(g, X_start);
  if (!q) {
    state.SkipWithError("no IK for the start pose");
    return;
  }
  g.cell->arm().ResetTo(*q);
  g.cell->clock().Sleep(3.0);  // the parts settle and fall asleep
  const int64_t free0 = g.cell->world().free_motion_steps(), steps0 = g.cell->world().step_count();
  MoveLegs(state, g, X_start);
  state.counters["free_step_share"] =
      double(g.cell->world().free_motion_steps() - free0) /
      double(std::max<int64_t>(1, g.cell->world().step_count() - steps0));
}
BENCHMARK(BM_RealTimeFactorFreeMotion)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(6);

}  // namespace
}  // namespace kittwin
