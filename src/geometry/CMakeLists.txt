# kittwin_geometry: 2D outlines (Clipper offsets, exact convex partition), meshes, mesh IO (assimp).
kittwin_add_library(kittwin_geometry
  SOURCES polygon_ops.cc mesh_builders.cc mesh_io.cc
  DEPS kittwin_common Eigen3::Eigen PkgConfig::POLYCLIPPING assimp::assimp)
