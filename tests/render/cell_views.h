// The paper cell as the camera sees it, for the golden images and the render benchmark: the
// scene (scenes/paper_cell.yaml, or tests/render/fallback_cell.yaml while that is absent), the
// layout of iteration N (Rng::ForIteration(seed, N).Derive("layout")) and the world with the
// arm placed by IK for a named view, as `kittwin render` makes it.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "common/error.h"
#include "common/rng.h"
#include "sim/sim_camera.h"
#include "scene/layout.h"
#include "scene/scene.h"

namespace kittwin::render::testing {

inline std::filesystem::path PaperCellPath() {
  return std::filesystem::path(KITTWIN_SOURCE_DIR) / "scenes" / "paper_cell.yaml";
}

inline std::filesystem::path CellPath() {
  if (std::filesystem::exists(PaperCellPath())) return PaperCellPath();
  return std::filesystem::path(KITTWIN_SOURCE_DIR) / "tests" / "render" / "fallback_cell.yaml";
}

struct CellView {
  scene::Scene scene;
  scene::Layout layout;
  sim::CameraPlacement placement;
  Pose X_WC;
  std::vector<PosedMesh> meshes;
  int triangles = 0;
};

inline std::unique_ptr<CellView> MakeCellView(const std::filesystem::path& scene_file,
                                              const std::string& view, uint64_t iteration = 0,
                                              bool with_arm = true) {
  auto cv = std::make_unique<CellView>();
  cv->scene = scene::LoadScene(scene_file);
  Rng layout_rng = Rng::ForIteration(cv->scene.seed, iteration).Derive("layout");
  cv->layout = scene::SampleLayout(cv->scene, layout_rng);
  const scene::View* v = cv->scene.FindView(view);
  if (!v) throw InputError(scene_file.string() + ": no view " + view);
  cv->X_WC = v->X_WC;
  cv->placement = sim::PlaceCameraInCell(cv->scene, cv->layout, cv->X_WC, with_arm);
  cv->meshes = sim::PosedMeshes(*cv->placement.world);
  for (const auto& m : cv->meshes) cv->triangles += static_cast<int>(m.mesh->triangles.size());
  return cv;
}

}  // namespace kittwin::render::testing
