if(TARGET kittwin_physics)
  kittwin_add_test(contact_normals_test SOURCES contact_normals_test.cc DEPS kittwin_physics)
  kittwin_add_test(prism_shapes_test SOURCES prism_shapes_test.cc DEPS kittwin_physics)
  kittwin_add_test(contact_visitor_test SOURCES contact_visitor_test.cc DEPS kittwin_physics)
  # Seated parts are judged by the benchmark's own rule (bench/scoring.h).
  kittwin_add_test(world_test SOURCES world_test.cc DEPS kittwin_physics kittwin_bench
                   LABELS integration)
endif()
