// `kittwin run`'s video: every 1/fps of simulated time one picture, DIR/%05d.png (640 x 480 per
// panel), of the whole cell from the front right (left) and, when the robot has a "tool_point"
// link, of the hand followed from the side (right). It reads the world; it changes nothing in it.
#pragma once

#include <filesystem>
#include <memory>

#include "common/pose.h"
#include "physics/world.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace kittwin::bench {

class OutsideVideo {
 public:
  /// Makes `dir`. The world and the scene must outlive this; fps > 0.
  OutsideVideo(const scene::Scene& scene, const physics::World& world,
               std::shared_ptr<render::Renderer> renderer, std::filesystem::path dir, double fps);
  /// A simulated clock's controller: called with the time of the step about to be taken, it
  /// writes the next picture once that time has come.
  void OnStep(double t);
  int frames() const { return frames_; }

 private:
  const physics::World& world_;
  std::shared_ptr<render::Renderer> renderer_;
  std::filesystem::path dir_;
  Pose X_WC_;  // the outside view
  CameraIntrinsics K_;
  int tool_link_;
  double period_s_;
  double next_s_ = 0.0;
  int frames_ = 0;
};

}  // namespace kittwin::bench
