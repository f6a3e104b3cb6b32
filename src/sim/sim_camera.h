// The simulated Carmine behind hw::RgbdCamera: renders the physics world's visual bodies (table,
// box, parts, arm, gripper) from where the camera is in the simulation (the world pose of the
// arm's flange link times the scene's mount X_FC), then applies the structured-light sensor model
// with the iteration's Rng. uint16 mm, 0 = no data. Throws InputError for a bad camera spec.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/rng.h"
#include "hw/rgbd_camera.h"
#include "physics/world.h"
#include "render/renderer.h"
#include "render/sensor_model.h"
#include "robot/joint_trajectory.h"
#include "robot/robot_model.h"
#include "scene/layout.h"
#include "scene/scene.h"

namespace kittwin::sim {

/// The sensor model settings of a scene's camera (range, baseline, noise switches).
render::SensorSpec SensorSpecFromCamera(const scene::CameraSpec& camera);

/// A physics world of scene + layout in which the arm (from scene.arm_urdf, gripper_urdf) is
/// placed by the UR10's analytic IK (nearest the usual tool-down home) so that the flange carries
/// the camera to X_WC; without the arm when `with_arm` is false or no IK solution exists.
/// What `kittwin render`, the golden images and the render benchmark show.
struct CameraPlacement {
  std::unique_ptr<physics::World> world;
  bool arm_placed = false;
  robot::JointVector q = robot::JointVector::Zero();
  std::string note;  // one line for people: how the arm was placed, or why not
};
CameraPlacement PlaceCameraInCell(const scene::Scene& scene, const scene::Layout& layout,
                                  const Pose& X_WC, bool with_arm);

/// The world's visual bodies as the renderer's posed meshes (valid while the world lives).
std::vector<render::PosedMesh> PosedMeshes(const physics::World& world);

struct SimCameraOptions {
  render::RenderOptions render;
  /// Link whose world pose is the flange F; empty: "flange", else "tool0".
  std::string flange_link;
  /// 0: Capture returns at once. > 0 (e.g. 1/30): Capture first advances `clock` (when given)
  /// to the next multiple of the period, as a real device blocks until its next frame.
  double frame_period_s = 0.0;
  /// Static meshes that are not physics bodies (the calibration plate), rendered with the
  /// world's; they must outlive the camera.
  std::vector<render::PosedMesh> extra_meshes;
};

class SimCamera : public hw::RgbdCamera {
 public:
  /// `world` must outlive the camera. `rng` is the iteration's sensor stream (e.g.
  /// Rng::ForIteration(seed, i).Derive("sensor")); each Capture draws from it. `clock` may be
  /// null. `renderer` may be shared between cameras (else one is made: ~20 ms).
  SimCamera(physics::World& world, const scene::CameraSpec& camera, Rng rng,
            const SimCameraOptions& options = {}, hw::Clock* clock = nullptr,
            std::shared_ptr<render::Renderer> renderer = nullptr);
  ~SimCamera() override;

  /// Where the camera is in the simulation (truth, for the simulator and tests): X_WF * X_FC
  /// with the flange link's pose, or the fixed pose if one was set.
  Pose TrueCameraPose() const;
  /// Pins the camera at X_WC instead of following the flange (worlds without a robot, tests).
  void SetFixedPose(const Pose& X_WC);
  /// The exact (noise-free) view of the last Capture, for debugging and tests.
  const render::RenderedView& last_view() const { return last_view_; }
  const render::SensorModel& model() const { return model_; }

 protected:
  CameraIntrinsics DoIntrinsics() override { return camera_.K; }
  DepthFrame DoCapture() override;

 private:
  physics::World& world_;
  scene::CameraSpec camera_;
  Rng rng_;
  SimCameraOptions options_;
  hw::Clock* clock_;
  std::shared_ptr<render::Renderer> renderer_;
  render::SensorModel model_;
  int flange_link_ = -1;
  bool fixed_ = false;
  Pose X_WC_fixed_ = Pose::Identity();
  std::vector<const geometry::TriangleMesh*> rendered_;
  render::RenderedView last_view_;
};

}  // namespace kittwin::sim
