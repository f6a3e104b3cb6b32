// How the simulated cell differs from its description, drawn from the run's seed: today the
// camera's true mount on the flange (scene errors.hand_eye). Each source has its own sub-stream
// of Rng(seed), so no other draw (layout, sensor, task: per iteration) moves.
#pragma once

#include <cstdint>

#include "common/pose.h"
#include "scene/scene.h"

namespace kittwin::sim {

/// The camera's true mount X_FC (flange F, m, rad): exactly scene.camera.X_FC when
/// errors.hand_eye is disabled; else X_FC with a translation offset (per flange axis
/// N(0, translation_sigma)) and a rotation exp([w]) after it (w per axis N(0, rotation_sigma)),
/// from the "errors.hand_eye" stream of Rng(seed). The same for every iteration of a run.
Pose TrueCameraMount(const scene::Scene& scene, uint64_t seed);

}  // namespace kittwin::sim
