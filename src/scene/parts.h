// Building PartSpecs: from a 2D outline (mm data files under assets/parts/) extruded to a
// height, or from a user's mesh (STL/OBJ/PLY: the footprint is taken from the mesh). The part
// frame P is put at the footprint's area centroid on the bottom face. Throws InputError.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "geometry/polygon.h"
#include "scene/scene.h"

namespace kittwin::scene {

/// A prismatic part from an outline (metres, any placement; it is re-centred on its centroid).
/// Fills mesh (Extrude) and pieces (ConvexPieces extruded over the height). `context` names the
/// source in error messages (an invalid outline, a non-positive height or mass).
PartSpec MakePartFromOutline(const std::string& name, const geometry::Polygon& outline,
                             double height_m, double mass_kg, double friction,
                             bool rotationally_symmetric, const std::string& context);

/// A part from a mesh (metres): footprint = FootprintOfMesh, height = z extent; the mesh is
/// moved so its footprint centroid is at the origin and its lowest point at z = 0. Collision
/// pieces are the footprint's prisms (parts are treated as prisms).
PartSpec MakePartFromMesh(const std::string& name, const geometry::TriangleMesh& mesh,
                          double mass_kg, double friction, bool rotationally_symmetric,
                          const std::string& context);

/// Max radial deviation (m) of the footprint's outer ring from a circle about its centroid;
/// with no holes (or concentric ones) below ~0.5 mm the part is rotationally symmetric.
double RoundnessError(const geometry::Polygon& footprint);

/// Loads a part-set file (the `parts:` list format of assets/parts/paper_set.yaml). Strict as
/// LoadScene. Relative mesh paths are resolved against the file's directory.
std::vector<PartSpec> LoadPartSet(const std::filesystem::path& path);

}  // namespace kittwin::scene
