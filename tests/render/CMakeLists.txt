# Render tests: OSMesa under ASan is slow and reports Mesa's own leaks, so the renderer-based
# tests are integration tests (they run in Release in tools/test).
kittwin_add_test(renderer_test SOURCES renderer_test.cc DEPS kittwin_render LABELS integration)
kittwin_add_test(sensor_model_test SOURCES sensor_model_test.cc DEPS kittwin_render LABELS integration)
# The frame files need no GL context: a unit test.
kittwin_add_test(frame_writer_test SOURCES frame_writer_test.cc DEPS kittwin_render LABELS unit)
# Golden images of the paper cell's overviews (needs the simulated cell: the arm placed by IK).
if(TARGET kittwin_sim)
  kittwin_add_test(golden_test SOURCES golden_test.cc DEPS kittwin_sim kittwin_render
                   LABELS integration)
endif()
