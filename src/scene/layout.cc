#include "scene/layout.h"

#include "common/error.h"

namespace kittwin::scene {

Layout SampleLayout(const Scene& scene, Rng& rng) { return SampleLayout(scene, rng, LayoutOptions{}); }

Layout SampleLayout(const Scene& scene, Rng&, const LayoutOptions&) {
  throw RuntimeFailure(scene.file.string() + ": SampleLayout is not implemented yet");
}

int PocketOfPart(const Scene& scene, int part) {
  for (size_t i = 0; i < scene.box.pockets.size(); ++i)
    if (scene.box.pockets[i].part == part) return static_cast<int>(i);
  return -1;
}

Pose PocketPoseInWorld(const Scene& scene, const Layout& layout, int part) {
  const int k = PocketOfPart(scene, part);
  KITTWIN_DEMAND_MSG(k >= 0, "PocketPoseInWorld: the part has no pocket");
  return layout.X_WB * scene.box.pockets[k].X_BH;
}

std::string CheckLayout(const Scene&, const Layout&, double) { return "not implemented"; }

}  // namespace kittwin::scene
