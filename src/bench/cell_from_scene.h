// Fills the task's CellDescription from a scene: what a real integrator would write down (robot
// mount, table, areas, views, mounts, intrinsics, the stage sections). Never the part meshes,
// outlines or true poses: the task must not see ground truth. With `backend: real` also the
// hardware section's speed caps (times arm.time_scale) and workspace box, so that every plan is
// one the real backend takes (InputError for a bad hardware section).
#pragma once

#include "scene/scene.h"
#include "task/cell_description.h"

namespace kittwin::bench {

task::CellDescription CellFromScene(const scene::Scene& scene);

/// Applies "--set section.key=value" overrides to the scene's stage sections (strategy, vision,
/// planning, physics); InputError naming the option for a bad form or section.
void ApplyOverrides(scene::Scene& scene, const std::vector<std::string>& sets);

}  // namespace kittwin::bench
