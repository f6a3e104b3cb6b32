# Vision tests. synthetic_scene.* is test support (exact ray-cast depth frames of extruded
# polygons), not a test of its own.
add_library(kittwin_vision_synthetic STATIC synthetic_scene.cc)
target_include_directories(kittwin_vision_synthetic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kittwin_vision_synthetic PUBLIC kittwin_vision PkgConfig::POLYCLIPPING)

foreach(t camera_geometry range_filter edge_detector contour_finder contour_analysis pca hungarian
          matcher icp debug_sink debug_draw board_calibration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}_test.cc)
    kittwin_add_test(vision_${t}_test SOURCES ${t}_test.cc
                     DEPS kittwin_vision kittwin_vision_synthetic LABELS unit)
  endif()
endforeach()

# The pipeline on synthetic random layouts: ray casting dominates, too slow under ASan.
kittwin_add_test(vision_pipeline_test SOURCES pipeline_test.cc
                 DEPS kittwin_vision kittwin_vision_synthetic LABELS integration)

# The issue's statistics on frames rendered by the project's own camera (render + src/sim).
if(TARGET kittwin_sim AND TARGET kittwin_scene)
  kittwin_add_test(vision_rendered_frames_test SOURCES rendered_frames_test.cc
                   DEPS kittwin_vision kittwin_sim kittwin_render kittwin_scene LABELS integration)
endif()
