#include "sim/cell_errors.h"

#include "common/rng.h"

namespace kittwin::sim {

Pose TrueCameraMount(const scene::Scene& scene, uint64_t seed) {
  const scene::HandEyeErrorSpec& e = scene.errors.hand_eye;
  if (!e.enabled) return scene.camera.X_FC;
  Rng rng = Rng(seed).Derive("errors.hand_eye");
  Eigen::Vector3d dt, w;
  for (int k = 0; k < 3; ++k) dt[k] = rng.Normal(0.0, e.translation_sigma_m);
  for (int k = 0; k < 3; ++k) w[k] = rng.Normal(0.0, e.rotation_sigma_rad);
  Pose X_FC = scene.camera.X_FC;
  X_FC.translation() += dt;
  if (w.norm() > 0)
    X_FC.linear() = X_FC.linear() * Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  return X_FC;
}

}  // namespace kittwin::sim
