# Vision benchmarks (docs/performance.md, ## Vision): the pipeline on one 640x480 frame of the
# paper-like part set and box, made by the tests' synthetic ray caster (compiled in here).
kittwin_add_benchmark(vision_bench
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/vision_pipeline.cc
          ${PROJECT_SOURCE_DIR}/tests/vision/synthetic_scene.cc
  DEPS kittwin_vision PkgConfig::POLYCLIPPING)
target_include_directories(vision_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/vision)
