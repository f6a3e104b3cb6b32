// The simulated Carmine on the simulated cell: the camera follows the flange (X_WF * X_FC), the
// gripper is in view, the table's depth is exact with noise off, frames are deterministic for a
// given Rng, and a camera pose can be pinned for worlds without a robot.
#include "sim/sim_camera.h"

#include <gtest/gtest.h>
#include <malloc.h>

#include <cmath>

#include "common/error.h"
#include "sim/sim_cell.h"
#include "robot/urdf_loader.h"
#include "scene/kitting_box.h"
#include "scene/parts.h"

namespace kittwin::sim {
namespace {

// llvmpipe: see engineering notes; raising M_MMAP_THRESHOLD too keeps image buffers on the heap.
const int kTrim = (mallopt(M_TRIM_THRESHOLD, 1 << 30), mallopt(M_MMAP_THRESHOLD, 1 << 30), 0);

std::filesystem::path Source(const std::string& rel) {
  return std::filesystem::path(KITTWIN_SOURCE_DIR) / rel;
}

scene::Scene CameraScene(bool noise) {
  scene::Scene s;
  s.name = "sim_camera_test";
  s.table.size_m = Eigen::Vector3d(2.0, 2.0, 0.05);
  geometry::Polygon square;
  square.outer = {{-0.03, -0.03}, {0.03, -0.03}, {0.03, 0.03}, {-0.03, 0.03}};
  s.parts.push_back(scene::MakePartFromOutline("square", square, 0.03, 0.1, 0.5, false, "test"));
  s.box = scene::MakeKittingBox(s.parts, scene::BoxOptions{});
  s.camera.K.width = 320;
  s.camera.K.height = 240;
  s.camera.K.fx = 291.5;
  s.camera.K.fy = 289.5;
  s.camera.K.cx = 159.5;
  s.camera.K.cy = 119.5;
  s.camera.X_FC = Pose(Eigen::Translation3d(0, 0.095, 0.035));
  s.camera.noise.enabled = noise;
  return s;
}

scene::Layout FarLayout() {
  scene::Layout l;
  l.X_WP = {PoseFromXyzRpy(-0.6, -0.6, 0, 0, 0, 0)};
  l.X_WB = PoseFromXyzRpy(-0.6, 0.6, 0, 0, 0, 0);
  return l;
}

struct Cell {
  explicit Cell(bool noise = false)
      : scene(CameraScene(noise)),
        cell(scene, FarLayout(), robot::LoadUrdf(Source("assets/robots/ur10.urdf")),
             robot::LoadUrdf(Source("assets/robots/robotiq_3f.urdf")), physics::WorldOptions{}) {}
  scene::Scene scene;
  SimCell cell;
};

TEST(SimCamera, FollowsTheFlangeAndSeesTheGripperAndTheTable) {
  Cell c;
  SimCamera cam(c.cell.world(), c.scene.camera, Rng(1));
  const Pose X_WF = c.scene.X_WR * c.cell.arm().kinematics().Forward(c.cell.arm().JointPositions());
  const Pose X_WC = cam.TrueCameraPose();
  EXPECT_LT((X_WC.translation() - (X_WF * c.scene.camera.X_FC).translation()).norm(), 1e-3);
  EXPECT_LT(AngleBetween(X_WC.linear(), X_WF.linear()), 1e-3);

  const DepthFrame f = cam.Capture();
  ASSERT_EQ(f.depth_mm.size(), 320u * 240u);
  ASSERT_EQ(f.rgb.size(), 320u * 240u * 3u);
  const render::RenderedView& view = cam.last_view();
  // The fingers hang in front of the camera, nearer than the sensor's minimum range.
  int gripper = 0, table = 0, table_ok = 0;
  const Eigen::Vector3d n_C = X_WC.linear().transpose() * Eigen::Vector3d::UnitZ();
  const double h = (X_WC.inverse() * Eigen::Vector3d::Zero()).dot(n_C);
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 320; ++u) {
      const float z = view.depth(u, v);
      if (z > 0 && z < 0.3) {
        ++gripper;
        EXPECT_EQ(f.at(u, v), 0);  // below the 0.35 m minimum: no data
      }
      const double z_table =
          h / n_C.dot(Eigen::Vector3d((u - 159.5) / 291.5, (v - 119.5) / 289.5, 1));
      if (z_table > 0.35 && z_table < 1.4 && std::abs(z - z_table) < 1e-4) {
        ++table;
        table_ok += std::abs(f.at(u, v) * 1e-3 - z_table) <= 0.5e-3 + 5e-6;
      }
    }
  EXPECT_GT(gripper, 100) << "the gripper should be in view";
  EXPECT_GT(table, 10000);
  EXPECT_EQ(table_ok, table);
}

TEST(SimCamera, SameRngSameFramesAndTimestampsFromTheWorld) {
  Cell a(true), b(true);
  SimCamera ca(a.cell.world(), a.scene.camera, Rng::ForIteration(7, 3).Derive("sensor"));
  SimCamera cb(b.cell.world(), b.scene.camera, Rng::ForIteration(7, 3).Derive("sensor"));
  for (int k = 0; k < 2; ++k) {
    const DepthFrame fa = ca.Capture(), fb = cb.Capture();
    EXPECT_EQ(fa.depth_mm, fb.depth_mm);
    EXPECT_EQ(fa.timestamp_us, std::llround(a.cell.world().time_s() * 1e6));
  }
}

TEST(SimCamera, WaitsForTheNextFrameWhenAskedAndCanBePinned) {
  Cell c;
  SimCameraOptions o;
  o.frame_period_s = 1.0 / 30;
  SimCamera cam(c.cell.world(), c.scene.camera, Rng(2), o, &c.cell.clock());
  c.cell.clock().Sleep(0.01);
  cam.Capture();
  EXPECT_NEAR(c.cell.world().time_s(), 1.0 / 30, c.cell.clock().step_s() + 1e-9);
  const Pose X_WC = PoseFromXyzRpy(0.6, 0.0, 0.8, M_PI, 0, 0);  // looking straight down
  cam.SetFixedPose(X_WC);
  EXPECT_TRUE(cam.TrueCameraPose().isApprox(X_WC));
  const DepthFrame f = cam.Capture();
  EXPECT_EQ(f.at(160, 120), 800);
  EXPECT_EQ(cam.Intrinsics().fx, 291.5);
}

TEST(SimCamera, BadCameraSpecIsAClearError) {
  Cell c;
  scene::CameraSpec bad = c.scene.camera;
  bad.K.width = 0;
  EXPECT_THROW(SimCamera(c.cell.world(), bad, Rng(1)), InputError);
  bad = c.scene.camera;
  bad.max_range_m = 0.1;
  EXPECT_THROW(SimCamera(c.cell.world(), bad, Rng(1)), InputError);
  SimCameraOptions o;
  o.flange_link = "no_such_link";
  EXPECT_THROW(SimCamera(c.cell.world(), c.scene.camera, Rng(1), o), InputError);
}

}  // namespace
}  // namespace kittwin::sim
