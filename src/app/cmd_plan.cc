// `kittwin plan`: the planner on the queries a benchmark iteration makes. For each iteration of
// the scene (layout stream Rng::ForIteration(seed, i).Derive("layout"), as `kittwin render` and
// the benchmark use), the tool goes from a view pose over the parts area to above each part and
// from there to above its pocket, 0.2-0.6 m over the table, looking down (heights from
// .Derive("plan-queries")). Obstacles: the table, plus (with --obstacles layout) the parts and
// the box as extruded footprints with the planning margin, standing in for perfect perception.
// Prints the success rate, CPU-time median / 95th percentile and every failure with its query.
// Bad options or scene -> InputError (exit 2); exit 1 when fewer than --min-success solved.
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/command.h"
#include "common/error.h"
#include "common/pose.h"
#include "common/rng.h"
#include "planning/cartesian.h"
#include "planning/collision_scene.h"
#include "planning/planner.h"
#include "planning/time_parameterization.h"
#include "robot/gripper_kinematics.h"
#include "robot/ur10_kinematics.h"
#include "robot/urdf_loader.h"
#include "scene/layout.h"
#include "scene/scene.h"

namespace kittwin::app {
namespace {

struct PlanArgs {
  std::string scene;
  int iterations = -1;
  int64_t seed = -1;
  std::string obstacles = "layout";
  std::string csv;
  double min_success = 0.995;
};

double CpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

std::string Joints(const robot::JointVector& q) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.4f %.4f %.4f %.4f %.4f %.4f", q[0], q[1], q[2], q[3], q[4],
                q[5]);
  return buf;
}

geometry::Ring Transformed(const geometry::Ring& ring, const Pose& X) {
  geometry::Ring out;
  for (const Eigen::Vector2d& p : ring) out.push_back((X * Eigen::Vector3d(p.x(), p.y(), 0)).head<2>());
  return out;
}

int Run(const PlanArgs& a) {
  const scene::Scene sc = scene::LoadScene(a.scene);
  const ParamSet& params = sc.planning;
  planning::CollisionSceneOptions opt;
  opt.X_WR = sc.X_WR;
  opt.gripper_joints = robot::GripperJointsAt(0, robot::GripperMode::kBasic).Named();
  // The same keys as the task's planning section (task/planning_motion.cc).
  opt.link_padding_m = params.Double("link_padding_m", opt.link_padding_m, 0.0, 0.1);
  const double margin = params.Double("obstacle_margin_m", 0.005, 0.0, 0.1);
  const planning::PlannerParams pp = planning::PlannerParams::FromParams(params);
  planning::CartesianParams::FromParams(params);
  planning::TimingParams::FromParams(params);
  params.RejectUnknown();

  const robot::RobotModel arm = robot::LoadUrdf(sc.arm_urdf);
  const robot::RobotModel gripper = robot::LoadUrdf(sc.gripper_urdf);
  const robot::Ur10Kinematics kin;
  const Pose X_FT = robot::ToolPointInFlange();
  const uint64_t seed = a.seed >= 0 ? static_cast<uint64_t>(a.seed) : sc.seed;
  const int iterations = a.iterations >= 0 ? a.iterations : sc.iterations;
  const double z_top = sc.table_top_z();
  const robot::JointVector guess =
      (robot::JointVector() << 0.0, -1.5, -1.7, -1.512, M_PI / 2, 0.0).finished();

  std::ofstream csv;
  if (!a.csv.empty()) {
    csv.open(a.csv);
    if (!csv) throw InputError("--csv: cannot write '" + a.csv + "'");
    csv << "iteration,query,status,cpu_ms,checks,attempts,length_rad,waypoints,x,y,z,yaw\n";
  }
  std::vector<double> cpu_ms;
  std::map<std::string, int> counts;
  int queries = 0, solved = 0, retries = 0;
  for (int it = 0; it < iterations; ++it) {
    const Rng base = Rng::ForIteration(seed, it);
    Rng layout_rng = base.Derive("layout");
    Rng query_rng = base.Derive("plan-queries");
    const scene::Layout layout = scene::SampleLayout(sc, layout_rng);
    planning::CollisionScene cs(arm, &gripper, opt);
    {
      Pose X_WB = sc.table.X_WT;
      X_WB.translation() -= X_WB.linear() * Eigen::Vector3d(0, 0, 0.5 * sc.table.size_m.z());
      cs.AddBox({"table", sc.table.size_m, X_WB});
    }
    if (a.obstacles == "layout") {
      for (size_t k = 0; k < sc.parts.size(); ++k) {
        planning::ExtrudedObstacle o;
        o.name = "part" + std::to_string(k);
        o.outline.outer = Transformed(sc.parts[k].footprint.outer, layout.X_WP[k]);
        o.z_min_m = z_top;
        o.z_max_m = z_top + sc.parts[k].height_m;
        o.margin_m = margin;
        cs.AddObstacle(o);
      }
      planning::ExtrudedObstacle box;
      box.name = "box";
      const Eigen::Vector3d s = sc.box.size_m;
      box.outline.outer = Transformed({{-s.x() / 2, -s.y() / 2}, {s.x() / 2, -s.y() / 2},
                                       {s.x() / 2, s.y() / 2}, {-s.x() / 2, s.y() / 2}},
                                      layout.X_WB);
      box.z_min_m = z_top;
      box.z_max_m = z_top + s.z();
      box.margin_m = margin;
      cs.AddObstacle(box);
    }
    planning::Planner planner(&cs, pp);
    auto down = [&](const Eigen::Vector2d& xy, double yaw) {
      return PoseFromXyzRpy(xy.x(), xy.y(), z_top + query_rng.Uniform(0.2, 0.6), M_PI, 0.0, yaw);
    };
    const Pose X_WT_view = down(sc.parts_area.center(), 0.0);
    const auto q_view =
        kin.InverseNearest(sc.X_WR.inverse() * X_WT_view * X_FT.inverse(), guess);
    if (!q_view) throw InputError(a.scene + ": no IK solution for a view pose over the parts area");
    robot::JointVector q = *q_view;
    int query = 0;
    for (size_t k = 0; k < sc.parts.size(); ++k) {
      const double part_yaw = RpyFromRotation(layout.X_WP[k].linear()).z();
      const Pose X_WH = scene::PocketPoseInWorld(sc, layout, static_cast<int>(k));
      const Pose goals[2] = {down(layout.X_WP[k].translation().head<2>(), part_yaw),
                             down(X_WH.translation().head<2>(), RpyFromRotation(X_WH.linear()).z())};
      for (const Pose& X_WT : goals) {
        const double c0 = CpuSeconds();
        const planning::PlanResult r = planner.PlanToPose(
            q, X_WT * X_FT.inverse(), kin, MixSeed(seed * 1000003u + it * 1009u + query));
        const double ms = 1e3 * (CpuSeconds() - c0);
        const Eigen::Vector3d p = X_WT.translation();
        const double yaw = RpyFromRotation(X_WT.linear()).z();
        ++queries;
        ++counts[planning::ToString(r.status)];
        retries += r.retries;
        cpu_ms.push_back(ms);
        if (r.status == planning::PlanStatus::kSolved) {
          ++solved;
          q = r.path.back();
        } else {
          std::printf("failure: iteration %d query %d: %s (%s) from q = [%s] to tool (%.4f %.4f "
                      "%.4f) yaw %.4f\n",
                      it, query, planning::ToString(r.status), r.message.c_str(),
                      Joints(q).c_str(), p.x(), p.y(), p.z(), yaw);
        }
        if (csv) {
          csv << it << ',' << query << ',' << planning::ToString(r.status) << ',' << ms << ','
              << r.checks << ',' << r.attempts << ',' << r.length_rad << ',' << r.path.size()
              << ',' << p.x() << ',' << p.y() << ',' << p.z() << ',' << yaw << '\n';
        }
        ++query;
      }
    }
  }
  std::sort(cpu_ms.begin(), cpu_ms.end());
  const double rate = queries ? static_cast<double>(solved) / queries : 1.0;
  std::printf("%s: %d iterations, %d queries, %d solved (%.2f%%), retries %d\n", a.scene.c_str(),
              iterations, queries, solved, 100.0 * rate, retries);
  for (const auto& [k, v] : counts) std::printf("  %-14s %d\n", k.c_str(), v);
  if (!cpu_ms.empty()) {
    std::printf("  planning CPU time: median %.3f ms, p95 %.3f ms, max %.3f ms\n",
                cpu_ms[cpu_ms.size() / 2],
                cpu_ms[std::min(cpu_ms.size() - 1, static_cast<size_t>(0.95 * cpu_ms.size()))],
                cpu_ms.back());
  }
  return rate >= a.min_success ? 0 : 1;
}

KITTWIN_COMMAND(plan, "plan",
                "Plan the benchmark's arm queries over a scene's random layouts; report success",
                [](CLI::App& app) -> RunFn {
                  auto args = std::make_shared<PlanArgs>();
                  app.add_option("--scene", args->scene, "scene file (YAML)")->required();
                  app.add_option("--iterations", args->iterations,
                                 "iterations (default: the scene's)");
                  app.add_option("--seed", args->seed, "seed (default: the scene's)");
                  app.add_option("--obstacles", args->obstacles,
                                 "layout: parts and box as obstacles; none: the table only")
                      ->check(CLI::IsMember({"layout", "none"}));
                  app.add_option("--csv", args->csv, "write one line per query to this file");
                  app.add_option("--min-success", args->min_success,
                                 "exit 1 below this solved fraction (default 0.995)")
                      ->check(CLI::Range(0.0, 1.0));
                  return [args] { return Run(*args); };
                });

}  // namespace
}  // namespace kittwin::app
