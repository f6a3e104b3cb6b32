#include "bench/outside_video.h"

#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "bench/iteration_pictures.h"
#include "common/file_io.h"
#include "sim/sim_camera.h"

namespace kittwin::bench {

namespace {

// An OpenCV camera frame at `eye` looking at `target`, the world's z up in the image.
Pose LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d r = f.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d d = f.cross(r);
  Pose X = Pose::Identity();
  X.linear().col(0) = r;
  X.linear().col(1) = d;
  X.linear().col(2) = f;
  X.translation() = eye;
  return X;
}

// A view of the whole cell from the front right, above the table, looking at the areas.
Pose OutsideView(const scene::Scene& s) {
  const Eigen::Vector2d c2 = 0.5 * (s.parts_area.center() + s.box_area.center());
  const Eigen::Vector3d target(c2.x(), c2.y(), s.table_top_z());
  return LookAt(target + Eigen::Vector3d(1.3, -1.1, 1.0), target);
}

// The hand view: from the side and a little above, 0.5 m from the fingertips' area.
Pose HandView(const Pose& X_WT) {
  const Eigen::Vector3d target = X_WT.translation() - Eigen::Vector3d(0, 0, 0.09);
  return LookAt(target + Eigen::Vector3d(0.36, -0.36, 0.12), target);
}

}  // namespace

OutsideVideo::OutsideVideo(const scene::Scene& scene, const physics::World& world,
                           std::shared_ptr<render::Renderer> renderer, std::filesystem::path dir,
                           double fps)
    : world_(world),
      renderer_(std::move(renderer)),
      dir_(std::move(dir)),
      X_WC_(OutsideView(scene)),
      tool_link_(world.FindLink("tool_point")),
      period_s_(1.0 / fps) {
  EnsureDirectory(dir_);
  K_.width = 640;
  K_.height = 480;
  K_.fx = K_.fy = 525;
  K_.cx = 319.5;
  K_.cy = 239.5;
}

void OutsideVideo::OnStep(double t) {
  if (t + 1e-9 < next_s_) return;
  next_s_ += period_s_;
  const std::vector<render::PosedMesh> meshes = sim::PosedMeshes(world_);
  // Left: the whole cell; right: the hand, followed (what a person watches a grasp with).
  cv::Mat bgr;
  for (int panel = 0; panel < (tool_link_ >= 0 ? 2 : 1); ++panel) {
    const Pose X = panel == 0 ? X_WC_ : HandView(world_.LinkPose(tool_link_));
    cv::Mat one = ViewBgr(renderer_->Render(meshes, X, K_));
    if (bgr.empty()) {
      bgr = one;
    } else {
      cv::hconcat(bgr, one, bgr);
    }
  }
  char name[32];
  std::snprintf(name, sizeof(name), "%05d.png", frames_++);
  SavePng(dir_ / name, bgr);
}

}  // namespace kittwin::bench
