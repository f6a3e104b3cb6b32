# kittwin_vision: the paper's pipeline on depth frames (docs/architecture.md, ## Vision).
kittwin_add_library(kittwin_vision
  SOURCES camera_geometry.cc range_filter.cc edge_detector.cc contour_finder.cc
          contour_analysis.cc pca.cc hungarian.cc matcher.cc icp.cc debug_sink.cc debug_draw.cc
          pipeline.cc median5.cc board_calibration.cc
  DEPS kittwin_common kittwin_geometry kittwin_frame_format ${OpenCV_LIBS} Eigen3::Eigen nlohmann_json::nlohmann_json)
