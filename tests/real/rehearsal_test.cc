// The rehearsal for the real cell: the whole kitting task for one part, the same task code with
// the real backends (UrArm over RTDE + URScript, RobotiqGripper over Modbus TCP) talking to the
// test peers, and the twin as the far end (the peers report the simulated arm and gripper). The
// camera is the twin's SimCamera (the OpenNI2 path has no peer). Asserts that every motion went
// over the wire and was executed by the simulated arm, the gripper was driven over Modbus, and the
// task ran to its end without an arm stop; placement quality is the benchmark's business.
#include <gtest/gtest.h>

#include "bench/cell_from_scene.h"
#include "peers/wired_twin.h"
#include "scene/scene.h"
#include "task/kitting_task.h"
#include "task/planning_motion.h"
#include "task/strategy_params.h"
#include "task/vision_perception.h"

namespace kittwin::real {
namespace {

TEST(RehearsalTest, TheKittingTaskForOnePartOverTheWireWithTheTwinBehind) {
  const scene::Scene scene = scene::LoadScene("tests/real/peers/rehearsal_cell.yaml");
  testing::WiredTwin twin(scene);
  auto& [it, cell, camera, arm_model, ur, robotiq, arm, gripper] = twin;

  task::VisionPerception perception(scene.vision);
  const task::CellDescription desc = bench::CellFromScene(scene);
  task::PlanningMotion motion(desc);
  const task::StrategyParams params = task::StrategyParams::FromParamSet("paper", scene.strategy);
  task::KittingTask task(desc, params, {&arm, &gripper, &camera, &cell.clock()}, perception,
                         motion);
  Rng task_rng = it.Derive("task");
  const task::TaskReport report = task.Run(task_rng);

  ASSERT_EQ(report.objects.size(), 1u);
  ASSERT_EQ(report.attempts.size(), 1u);
  const task::AttemptReport& a = report.attempts[0];
  EXPECT_NE(a.status, task::AttemptStatus::kArmStopped) << a.stage << ": " << a.message;
  // Every motion the task made went over RTDE and was executed by the simulated arm.
  EXPECT_GT(arm.motions_sent(), 2);
  const auto results = arm_model->results();
  EXPECT_EQ(static_cast<int>(results.size()), arm.motions_sent());
  for (const auto& r : results) EXPECT_EQ(r.status, hw::MotionStatus::kDone) << r.message;
  EXPECT_LT((arm.GetState().q - cell.arm().JointPositions()).cwiseAbs().maxCoeff(), 5e-3);
  // The gripper was driven over Modbus (writes and reads, unit id 2).
  const auto f = robotiq.function_codes();
  EXPECT_NE(std::find(f.begin(), f.end(), 16), f.end());
  std::printf("rehearsal: %s at stage %s, %d motions over RTDE, %zu Modbus requests, %d grasps\n",
              task::ToString(a.status), a.stage.c_str(), arm.motions_sent(), f.size(), a.grasps);
}

}  // namespace
}  // namespace kittwin::real
