if(TARGET kittwin_serve AND TARGET kittwin_replay AND EXISTS ${PROJECT_SOURCE_DIR}/src/serve/served_twin.cc)
  kittwin_add_test(cmd_hw_test SOURCES cmd_hw_test.cc DEPS kittwin_serve kittwin_replay
                   LABELS integration)
  add_dependencies(cmd_hw_test kittwin)
endif()
