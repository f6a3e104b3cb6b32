// Kinematics and planning speed: UR10 FK / IK throughput, collision checks per second, planning
// time (median, 95th percentile) on the benchmark's typical queries (tool above the parts area
// <-> above the box area, 0.2-0.6 m over the table, looking down) and on detour queries (a wall
// between the areas forces OMPL to plan), Cartesian descents and time parameterisation.
// Wall-clock time is measured here only, never used in a decision.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

#include "planning/cartesian.h"
#include "planning/planner.h"
#include "planning/time_parameterization.h"
#include "robot/forward_kinematics.h"
#include "test_cell.h"

namespace kittwin::planning {
namespace {

using robot::JointVector;
using testing::TestCell;

TestCell& Cell() {
  static TestCell cell;
  return cell;
}

std::vector<JointVector> RandomConfigs(int n) {
  Rng rng(11);
  std::vector<JointVector> qs;
  const auto& lim = Cell().kin.limits();
  for (int i = 0; i < n; ++i) {
    JointVector q;
    for (int j = 0; j < 6; ++j) q[j] = rng.Uniform(lim.lower[j], lim.upper[j]);
    qs.push_back(q);
  }
  return qs;
}

void BM_Ur10Forward(benchmark::State& state) {
  const auto qs = RandomConfigs(1024);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(Cell().kin.Forward(qs[i++ & 1023]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Ur10Forward);

void BM_UrdfTreeForward(benchmark::State& state) {
  const auto qs = RandomConfigs(1024);
  const robot::KinematicTree tree(Cell().arm);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(tree.LinkPoses(qs[i++ & 1023]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_UrdfTreeForward);

void BM_Ur10InverseAll(benchmark::State& state) {
  std::vector<Pose> poses;
  for (const auto& q : RandomConfigs(1024)) poses.push_back(Cell().kin.Forward(q));
  size_t i = 0, sols = 0;
  for (auto _ : state) sols += Cell().kin.InverseAll(poses[i++ & 1023]).size();
  state.SetItemsProcessed(state.iterations());
  state.counters["solutions_per_pose"] = static_cast<double>(sols) / state.iterations();
}
BENCHMARK(BM_Ur10InverseAll);

void BM_Ur10InverseNearest(benchmark::State& state) {
  const auto qs = RandomConfigs(1024);
  std::vector<Pose> poses;
  for (const auto& q : qs) poses.push_back(Cell().kin.Forward(q));
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(Cell().kin.InverseNearest(poses[i & 1023], qs[i & 1023]));
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Ur10InverseNearest);

// Collision checks at configurations of the typical queries (tool above the areas).
void BM_CollisionCheck(benchmark::State& state) {
  auto scene = Cell().MakeScene();
  Rng rng(3);
  std::vector<JointVector> qs;
  while (qs.size() < 1024) {
    const auto q = Cell().kin.InverseNearest(Cell().Flange(Cell().RandomAbove(rng, qs.size() % 2)),
                                             Cell().home);
    if (q) qs.push_back(*q);
  }
  size_t i = 0, valid = 0;
  for (auto _ : state) valid += scene->IsValid(qs[i++ & 1023]);
  state.SetItemsProcessed(state.iterations());
  // Google Benchmark's rates are per CPU second: checks per second of one busy core.
  state.counters["checks_per_s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
  state.counters["valid_fraction"] = static_cast<double>(valid) / state.iterations();
}
BENCHMARK(BM_CollisionCheck);

// Thread CPU time (s): the machine is shared, so wall time overstates the cost.
double CpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

struct Query {
  JointVector start;
  Pose goal;
};

std::vector<Query> TypicalQueries(int n) {
  Rng rng(2016);
  std::vector<Query> out;
  JointVector q = Cell().home;
  while (static_cast<int>(out.size()) < n) {
    const Pose a = Cell().RandomAbove(rng, true);
    const Pose b = Cell().RandomAbove(rng, false);
    const auto qa = Cell().kin.InverseNearest(Cell().Flange(a), q);
    if (!qa) continue;
    out.push_back({*qa, Cell().Flange(b)});
  }
  return out;
}

void AddWall(CollisionScene* scene) {
  ExtrudedObstacle wall;
  wall.name = "wall";
  wall.outline.outer = {{0.3, -0.01}, {1.1, -0.01}, {1.1, 0.01}, {0.3, 0.01}};
  wall.z_min_m = 0.0;
  wall.z_max_m = 0.75;
  wall.margin_m = 0.01;
  scene->AddObstacle(wall);
}

// One query per iteration; the per-query times give the median and 95th percentile.
void RunPlanning(benchmark::State& state, bool wall) {
  auto scene = Cell().MakeScene();
  if (wall) AddWall(scene.get());
  Planner planner(scene.get());
  const std::vector<Query> queries = TypicalQueries(200);
  std::vector<double> ms, wall_ms;
  size_t i = 0, solved = 0, planned = 0;
  int64_t checks = 0;
  double check_time_s = 0;
  for (auto _ : state) {
    const Query& q = queries[i % queries.size()];
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = CpuSeconds();
    const PlanResult r = planner.PlanToPose(q.start, q.goal, Cell().kin, 100 + i);
    const double dt = CpuSeconds() - c0;
    wall_ms.push_back(
        1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    ms.push_back(1e3 * dt);
    checks += r.checks;
    check_time_s += dt;
    solved += r.status == PlanStatus::kSolved;
    planned += r.path.size() > 2;
    ++i;
  }
  std::sort(ms.begin(), ms.end());
  std::sort(wall_ms.begin(), wall_ms.end());
  const size_t p95 = std::min(ms.size() - 1, static_cast<size_t>(0.95 * ms.size()));
  state.counters["median_cpu_ms"] = ms[ms.size() / 2];
  state.counters["p95_cpu_ms"] = ms[p95];
  state.counters["median_wall_ms"] = wall_ms[ms.size() / 2];
  state.counters["p95_wall_ms"] = wall_ms[p95];
  state.counters["solved_fraction"] = static_cast<double>(solved) / ms.size();
  state.counters["ompl_fraction"] = static_cast<double>(planned) / ms.size();
  state.counters["checks_per_query"] = static_cast<double>(checks) / ms.size();
  state.counters["checks_per_cpu_s"] = checks / check_time_s;
}

void BM_PlanTypical(benchmark::State& state) { RunPlanning(state, false); }
BENCHMARK(BM_PlanTypical)->Iterations(400)->Unit(benchmark::kMillisecond);

void BM_PlanDetourWall(benchmark::State& state) { RunPlanning(state, true); }
BENCHMARK(BM_PlanDetourWall)->Iterations(100)->Unit(benchmark::kMillisecond);

void BM_CartesianDescent20cm(benchmark::State& state) {
  auto scene = Cell().MakeScene(false);
  const Pose top = Cell().ToolDown(0.6, -0.45, 0.35, 0.4);
  const Pose bottom = Cell().ToolDown(0.6, -0.45, 0.15, 0.4);
  const auto q0 = Cell().kin.InverseNearest(Cell().Flange(top), Cell().home);
  for (auto _ : state)
    benchmark::DoNotOptimize(PlanCartesian(scene.get(), Cell().kin, *q0, bottom, Cell().X_FT));
}
BENCHMARK(BM_CartesianDescent20cm)->Unit(benchmark::kMillisecond);

void BM_TimeParameterize5Waypoints(benchmark::State& state) {
  Rng rng(5);
  std::vector<JointVector> path;
  for (int i = 0; i < 5; ++i) {
    JointVector q;
    for (int j = 0; j < 6; ++j) q[j] = rng.Uniform(-2, 2);
    path.push_back(q);
  }
  for (auto _ : state) benchmark::DoNotOptimize(TimeParameterize(path));
}
BENCHMARK(BM_TimeParameterize5Waypoints)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace kittwin::planning
