#include "sim/sim_camera.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.h"
#include "robot/ur10_kinematics.h"
#include "robot/urdf_loader.h"

namespace kittwin::sim {

render::SensorSpec SensorSpecFromCamera(const scene::CameraSpec& c) {
  render::SensorSpec s;
  s.min_range_m = c.min_range_m;
  s.max_range_m = c.max_range_m;
  s.baseline_m = c.baseline_m;
  s.noise = c.noise.enabled;
  s.quantization = c.noise.quantization;
  s.axial = c.noise.axial;
  s.lateral = c.noise.lateral;
  s.shadows = c.noise.shadows;
  return s;
}

std::vector<render::PosedMesh> PosedMeshes(const physics::World& world) {
  std::vector<render::PosedMesh> meshes;
  for (const auto& b : world.VisualBodies()) meshes.push_back({b.mesh, b.X_WM, b.rgb});
  return meshes;
}

CameraPlacement PlaceCameraInCell(const scene::Scene& scene, const scene::Layout& layout,
                                  const Pose& X_WC, bool with_arm) {
  CameraPlacement out;
  if (!with_arm) {
    out.world = std::make_unique<physics::World>(scene, layout);
    out.note = "the arm is left out: the camera stands free";
    return out;
  }
  const robot::RobotModel arm = robot::LoadUrdf(scene.arm_urdf);
  const robot::RobotModel gripper = robot::LoadUrdf(scene.gripper_urdf);
  const robot::Ur10Kinematics kin;
  const Pose X_BF = scene.X_WR.inverse() * X_WC * scene.camera.X_FC.inverse();
  robot::JointVector home;
  home << 0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0;
  const std::optional<robot::JointVector> q = kin.InverseNearest(X_BF, home);
  if (!q) {
    out.world = std::make_unique<physics::World>(scene, layout);
    out.note =
        "no UR10 IK solution within the joint limits for this camera pose: the arm is "
        "left out, the camera stands free";
    return out;
  }
  out.world = std::make_unique<physics::World>(scene, layout, &arm, &gripper);
  const std::vector<int>& joints = out.world->arm_joints();
  for (int k = 0; k < 6 && k < static_cast<int>(joints.size()); ++k)
    out.world->ResetJointPosition(joints[k], (*q)[k]);
  int flange = out.world->FindLink("flange");
  if (flange < 0) flange = out.world->FindLink("tool0");
  const double err =
      flange < 0
          ? -1.0
          : ((out.world->LinkPose(flange) * scene.camera.X_FC).translation() - X_WC.translation())
                .norm();
  out.arm_placed = true;
  out.q = *q;
  std::ostringstream note;
  note << "the arm is placed by IK (q = " << q->transpose().format(Eigen::IOFormat(4, 0, ", ", ""))
       << " rad; camera " << err * 1e3 << " mm from the asked pose), gripper on the flange";
  out.note = note.str();
  return out;
}

SimCamera::SimCamera(physics::World& world, const scene::CameraSpec& camera, Rng rng,
                     const SimCameraOptions& options, hw::Clock* clock,
                     std::shared_ptr<render::Renderer> renderer)
    : world_(world),
      camera_(camera),
      rng_(rng),
      options_(options),
      clock_(clock),
      renderer_(renderer ? std::move(renderer)
                         : std::make_shared<render::Renderer>(options.render)),
      model_(SensorSpecFromCamera(camera)) {
  render::CheckView(Pose::Identity(), camera_.K);
  if (!(options_.frame_period_s >= 0 && std::isfinite(options_.frame_period_s)))
    throw InputError("sim camera: frame_period_s must be >= 0");
  if (world_.has_robot()) {
    if (!options_.flange_link.empty()) {
      flange_link_ = world_.FindLink(options_.flange_link);
      if (flange_link_ < 0)
        throw InputError("sim camera: the world has no link '" + options_.flange_link + "'");
    } else {
      for (const char* name : {"flange", "tool0"})
        if (flange_link_ < 0) flange_link_ = world_.FindLink(name);
    }
  }
}

SimCamera::~SimCamera() {
  // A shared renderer outlives this world's meshes: drop their cached buffers.
  for (const auto* mesh : rendered_) renderer_->Forget(mesh);
}

void SimCamera::SetFixedPose(const Pose& X_WC) {
  fixed_ = true;
  X_WC_fixed_ = X_WC;
}

Pose SimCamera::TrueCameraPose() const {
  if (fixed_) return X_WC_fixed_;
  if (flange_link_ < 0)
    throw InputError("sim camera: the world has no flange link and no fixed camera pose was set");
  return world_.LinkPose(flange_link_) * camera_.X_FC;
}

DepthFrame SimCamera::DoCapture() {
  if (clock_ && options_.frame_period_s > 0) {
    const double now = clock_->Now();
    const double next = std::ceil(now / options_.frame_period_s - 1e-9) * options_.frame_period_s;
    if (next > now) clock_->Sleep(next - now);
  }
  const std::vector<physics::VisualBody> bodies = world_.VisualBodies();
  std::vector<render::PosedMesh> meshes;
  meshes.reserve(bodies.size());
  for (const auto& b : bodies) {
    meshes.push_back({b.mesh, b.X_WM, b.rgb});
    if (std::find(rendered_.begin(), rendered_.end(), b.mesh) == rendered_.end())
      rendered_.push_back(b.mesh);
  }
  for (const auto& m : options_.extra_meshes) {
    meshes.push_back(m);
    if (std::find(rendered_.begin(), rendered_.end(), m.mesh) == rendered_.end())
      rendered_.push_back(m.mesh);
  }
  renderer_->RenderInto(meshes, TrueCameraPose(), camera_.K, /*with_colour=*/true, &last_view_);
  DepthFrame frame = model_.Apply(last_view_, rng_);
  frame.timestamp_us = static_cast<int64_t>(std::llround(world_.time_s() * 1e6));
  return frame;
}

}  // namespace kittwin::sim
