// The scene's optional calibration: and errors: sections (scene.h: CalibrationSpec, ErrorSpec),
// read strictly: a wrong type, an out-of-range number or an unknown key throws InputError
// "FILE:LINE: KEY: value 'V': ...", as do a plate off the table or over the parts or box area.
#pragma once

#include "scene/scene.h"
#include "scene/yaml_reader.h"

namespace kittwin::scene {

/// Reads root's calibration: (if present) into s.calibration. Needs s.table, s.X_WR and the
/// areas already read (the plate must lie on the table, within reach, beside both areas).
void ReadCalibrationSection(const YamlReader& root, Scene& s);

/// Reads root's errors: (if present) into s.errors; every source defaults to disabled.
void ReadErrorSection(const YamlReader& root, Scene& s);

}  // namespace kittwin::scene
