# kittwin_mesh_io: mesh files through assimp and a mesh's footprint (namespace kittwin::geometry).
# Apart from kittwin_geometry so that the outline code does not carry assimp to its users (vision).
kittwin_add_library(kittwin_mesh_io
  SOURCES mesh_io.cc
  DEPS kittwin_geometry kittwin_common
  PRIVATE_DEPS assimp::assimp)
