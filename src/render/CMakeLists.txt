# kittwin_render: OSMesa depth + colour of posed meshes, the Carmine sensor model, frame files.
# OSMesa alone (it exports the gl* symbols); never libGL next to it (glGetString returns NULL).
if(TARGET kittwin_geometry)
  set(_render_geometry kittwin_geometry)
else()
  set(_render_geometry kittwin_common)
endif()
kittwin_add_library(kittwin_render
  SOURCES renderer.cc sensor_model.cc frame_writer.cc
  DEPS ${_render_geometry} kittwin_common kittwin_frame_format PkgConfig::OSMESA Eigen3::Eigen
       opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)
