# kittwin_geometry: 2D outlines (Clipper offsets, exact convex partition, hulls, area moments) and
# meshes in memory. Mesh files (assimp) are src/mesh_io's.
kittwin_add_library(kittwin_geometry
  SOURCES polygon_ops.cc mesh_builders.cc
  DEPS kittwin_common Eigen3::Eigen PRIVATE_DEPS PkgConfig::POLYCLIPPING)
