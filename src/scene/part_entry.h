// Internal to kittwin_scene: reading part entries (outline or mesh) from a YAML list, shared by
// LoadPartSet and LoadScene. Strict: InputError naming file, key path and value.
#pragma once

#include <vector>

#include "scene/scene.h"
#include "scene/yaml_reader.h"

namespace kittwin::scene {

/// One part entry: name, outline_mm (+ holes_mm) and height_mm, or mesh + mesh_unit; mass_g,
/// friction, rotationally_symmetric; optional description and family (the generated
/// family it was drawn from, PartSpec::family).
PartSpec ReadPartEntry(const YamlReader& entry);

/// A non-empty list of part entries with distinct names.
std::vector<PartSpec> ReadPartList(const YamlReader& list);

}  // namespace kittwin::scene
