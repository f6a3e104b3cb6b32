# The kittwin program's answers to bad input, as a user meets them: tables of broken scenes and
# command lines, each with its exit code and a fragment of its message (they run the program).
if(TARGET kittwin)
  kittwin_add_test(cmd_validate_test SOURCES cmd_validate_test.cc cli_case.cc DEPS kittwin_common)
  add_dependencies(cmd_validate_test kittwin)
  kittwin_add_test(cmd_bench_test SOURCES cmd_bench_test.cc cli_case.cc
                   DEPS kittwin_common kittwin_vision kittwin_frame_format LABELS integration)
  add_dependencies(cmd_bench_test kittwin)
  kittwin_add_test(cmd_parts_test SOURCES cmd_parts_test.cc cli_case.cc DEPS kittwin_common
                   LABELS integration)
  add_dependencies(cmd_parts_test kittwin)
  kittwin_add_test(cmd_suite_test SOURCES cmd_suite_test.cc cli_case.cc DEPS kittwin_common
                   LABELS integration)
  add_dependencies(cmd_suite_test kittwin)
endif()
if(TARGET kittwin_serve AND TARGET kittwin_replay AND EXISTS ${PROJECT_SOURCE_DIR}/src/serve/served_twin.cc)
  kittwin_add_test(cmd_hw_test SOURCES cmd_hw_test.cc DEPS kittwin_serve kittwin_replay
                   LABELS integration)
  add_dependencies(cmd_hw_test kittwin)
endif()
if(TARGET kittwin AND EXISTS ${PROJECT_SOURCE_DIR}/src/app/cmd_calibrate.cc)
  kittwin_add_test(cmd_calibrate_test SOURCES cmd_calibrate_test.cc cli_case.cc DEPS kittwin_common)
  add_dependencies(cmd_calibrate_test kittwin)
endif()
