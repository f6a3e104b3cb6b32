# kittwin_scene: scene structs, strict YAML loading, parts, the kitting-box generator, layouts.
kittwin_add_library(kittwin_scene
  SOURCES scene.cc parts.cc kitting_box.cc layout.cc yaml_reader.cc calibration_section.cc
  DEPS kittwin_geometry kittwin_common yaml-cpp PRIVATE_DEPS kittwin_mesh_io)
