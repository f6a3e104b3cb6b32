if(TARGET kittwin_physics)
  kittwin_add_test(prism_shapes_test SOURCES prism_shapes_test.cc DEPS kittwin_physics)
  kittwin_add_test(world_test SOURCES world_test.cc DEPS kittwin_physics LABELS integration)
endif()
