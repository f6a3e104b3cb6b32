if(TARGET kittwin_serve AND TARGET kittwin_bench AND EXISTS ${PROJECT_SOURCE_DIR}/src/serve/served_twin.cc)
  kittwin_add_test(served_twin_test SOURCES served_twin_test.cc DEPS kittwin_serve kittwin_bench
                   LABELS integration)
  add_dependencies(served_twin_test kittwin)
endif()
