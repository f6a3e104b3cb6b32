// Mesh files through assimp (STL, OBJ, PLY and whatever else assimp reads), and the footprint of
// a mesh. Meshes in memory are in metres; files may be in other units (`metres_per_unit`: 0.001
// for a printer's millimetre STL). Unreadable files throw InputError naming the path.
#pragma once

#include <filesystem>

#include "geometry/mesh.h"
#include "geometry/polygon.h"

namespace kittwin::geometry {

/// Loads every mesh of the file as one triangle mesh (polygons triangulated, identical vertices
/// joined), scaled by `metres_per_unit`. Throws InputError if the file is missing, unreadable or
/// holds no triangles.
TriangleMesh LoadMesh(const std::filesystem::path& path, double metres_per_unit = 1.0);

/// Writes the mesh in the format given by the extension (.stl binary, .obj, .ply binary),
/// vertices multiplied by `units_per_metre` (1000 writes millimetres). Creates the parent
/// directory. Throws InputError for an unknown extension, RuntimeFailure if writing fails.
void SaveMesh(const TriangleMesh& mesh, const std::filesystem::path& path,
              double units_per_metre = 1.0);

/// The mesh's footprint: the union of all triangles projected on the xy plane (each counted
/// with positive orientation), the largest connected piece with its holes. For an extruded
/// outline it is that outline. Throws InputError if the projection has no area.
Polygon FootprintOfMesh(const TriangleMesh& mesh);

}  // namespace kittwin::geometry
