#include "hw/sim/sim_camera.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace kittwin::hw::sim {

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

SimCamera::SimCamera(physics::World& world, const scene::CameraSpec& camera, Rng rng,
                     const SimCameraOptions& options, Clock* clock,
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
  last_view_ = renderer_->Render(meshes, TrueCameraPose(), camera_.K, /*with_colour=*/true);
  DepthFrame frame = model_.Apply(last_view_, rng_);
  frame.timestamp_us = static_cast<int64_t>(std::llround(world_.time_s() * 1e6));
  return frame;
}

}  // namespace kittwin::hw::sim
