// What a benchmark run checks before its first iteration, in one place, so that `kittwin
// validate` and `kittwin bench` refuse the same scenes: the URDFs (readable, an arm and a
// gripper), every stage's parameters, that iteration 0 can be laid out, that the overviews see
// their areas and the arm reaches the views and the areas. Each check throws InputError naming
// the scene file, the key and the value.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace kittwin::bench {

/// Runs every check for a run of `strategy` ("paper" or "improved") with `seed`.
void CheckSceneForRun(const scene::Scene& scene, const std::string& strategy, uint64_t seed);

/// The checks that need no simulated cell: stage parameters (strategy, vision, planning,
/// physics) and the URDF content. Called by CheckSceneForRun.
void CheckStageParameters(const scene::Scene& scene, const std::string& strategy);

/// Refuses "--set strategy.K=V" that the chosen strategy would not read: a key of the other
/// strategy (strategy.<other>.K), or a bare key the scene's strategy.<strategy>.K overrides.
void CheckOverridesAreRead(const scene::Scene& scene, const std::string& strategy,
                           const std::vector<std::string>& sets);

}  // namespace kittwin::bench
