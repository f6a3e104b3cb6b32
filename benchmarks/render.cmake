# The synthetic Carmine (CAMERA): render + read-back + sensor model on the paper cell at 640x480.
# Numbers: docs/performance.md "## Camera". Run: build/benchmarks/render_bench
if(TARGET kittwin_sim)
  kittwin_add_benchmark(render_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/render_camera.cc
                        DEPS kittwin_sim kittwin_render)
  target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
endif()
