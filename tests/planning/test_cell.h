// A typical kitting cell for planning tests and benchmarks: the UR10 on a table top (z = 0), a
// parts area in front-right and a box area in front-left (our own test numbers, like
// scenes/paper_cell.yaml's coarse areas), the detected box and parts as extruded obstacles, and
// the benchmark's query type: tool above one area <-> above the other, 0.2-0.6 m over the table,
// camera (tool axis) looking down, random yaw.
#pragma once

#include <cmath>
#include <memory>

#include "common/rng.h"
#include "planning/collision_scene.h"
#include "robot/gripper_kinematics.h"
#include "robot/ur10_kinematics.h"
#include "robot/urdf_loader.h"

namespace kittwin::planning::testing {

struct TestCell {
  robot::RobotModel arm = robot::LoadUrdf("assets/robots/ur10.urdf");
  robot::RobotModel gripper = robot::LoadUrdf("assets/robots/robotiq_3f.urdf");
  robot::Ur10Kinematics kin;
  Pose X_FT = robot::ToolPointInFlange();
  // Areas (x, y ranges in W, metres).
  Eigen::Vector2d parts_min{0.45, -0.75}, parts_max{0.85, -0.25};
  Eigen::Vector2d box_min{0.45, 0.25}, box_max{0.85, 0.75};
  // A "camera looking down" home: tool axis along -z.
  robot::JointVector home =
      (robot::JointVector() << 0.0, -1.5, -1.7, -1.5 + (-3 * M_PI / 2 + 4.7), M_PI / 2, 0.0).finished();

  std::unique_ptr<CollisionScene> MakeScene(bool obstacles = true) {
    auto s = std::make_unique<CollisionScene>(arm, &gripper);
    s->AddBox({"table", Eigen::Vector3d(2.0, 2.0, 0.05), PoseAt(0.3, 0.0, -0.025)});
    s->AddBox({"mount", Eigen::Vector3d(0.3, 0.3, 0.01), PoseAt(0.0, 0.0, -0.005)});
    if (obstacles) {
      ExtrudedObstacle box;
      box.name = "box";
      box.outline.outer = {{-0.16, -0.11}, {0.16, -0.11}, {0.16, 0.11}, {-0.16, 0.11}};
      box.z_min_m = 0.0;
      box.z_max_m = 0.05;
      box.X_WO = PoseFromXyzRpy(0.65, 0.5, 0.0, 0, 0, 0.3);
      box.margin_m = 0.01;
      s->AddObstacle(box);
      for (int i = 0; i < 3; ++i) {
        ExtrudedObstacle part;
        part.name = "part" + std::to_string(i);
        for (int k = 0; k < 12; ++k)
          part.outline.outer.emplace_back(0.03 * std::cos(k * M_PI / 6), 0.03 * std::sin(k * M_PI / 6));
        part.z_min_m = 0.0;
        part.z_max_m = 0.04;
        part.X_WO = PoseAt(0.55 + 0.12 * i, -0.5 + 0.08 * (i % 2), 0.0);
        s->AddObstacle(part);
      }
    }
    return s;
  }

  static Pose PoseAt(double x, double y, double z) {
    Pose X = Pose::Identity();
    X.translation() = Eigen::Vector3d(x, y, z);
    return X;
  }

  /// Tool point at (x, y, h), tool z looking down, yaw about the vertical.
  Pose ToolDown(double x, double y, double h, double yaw) const {
    return PoseFromXyzRpy(x, y, h, M_PI, 0.0, yaw);
  }

  Pose RandomAbove(Rng& rng, bool parts_area) const {
    const Eigen::Vector2d lo = parts_area ? parts_min : box_min;
    const Eigen::Vector2d hi = parts_area ? parts_max : box_max;
    return ToolDown(rng.Uniform(lo.x(), hi.x()), rng.Uniform(lo.y(), hi.y()), rng.Uniform(0.2, 0.6),
                    rng.Uniform(-M_PI, M_PI));
  }

  /// The flange pose for a tool pose.
  Pose Flange(const Pose& X_WT) const { return X_WT * X_FT.inverse(); }
};

}  // namespace kittwin::planning::testing
