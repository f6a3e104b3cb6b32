# kittwin_bench: the benchmark machinery (records, results files, shards, workers, merge, report),
# and, once the simulated cell exists, the twin's iteration (scoring against truth).
set(KITTWIN_BENCH_SOURCES attempt_record.cc results_log.cc summary.cc svg_plot.cc
    results_files.cc progress.cc runner.cc bench_cli.cc compare.cc)
set(KITTWIN_BENCH_DEPS kittwin_common nlohmann_json::nlohmann_json CLI11::CLI11)
if(TARGET kittwin_scene)  # the scoring rules need the scene's parts and pockets only
  list(APPEND KITTWIN_BENCH_SOURCES scoring.cc)
  list(APPEND KITTWIN_BENCH_DEPS kittwin_scene kittwin_geometry)
endif()
if(TARGET kittwin_scene AND TARGET kittwin_vision)  # a suite's part features, report, files
  list(APPEND KITTWIN_BENCH_SOURCES part_features.cc suite_report.cc suite_files.cc suite_runner.cc)
  list(APPEND KITTWIN_BENCH_DEPS kittwin_scene kittwin_geometry kittwin_vision)
endif()
if(TARGET kittwin_sim AND TARGET kittwin_task AND TARGET kittwin_scene
   AND EXISTS ${PROJECT_SOURCE_DIR}/src/sim/sim_camera.cc)
  list(APPEND KITTWIN_BENCH_SOURCES cell_from_scene.cc scene_check.cc timed_ports.cc
       iteration_pictures.cc iteration_scorer.cc outside_video.cc sim_runner.cc real_runner.cc
       part_generator.cc part_families.cc sim_suite.cc calibration_file.cc calibrate_run.cc)
  list(APPEND KITTWIN_BENCH_DEPS kittwin_sim kittwin_task kittwin_scene kittwin_vision
       kittwin_render kittwin_geometry kittwin_robot kittwin_mesh_io)
endif()
if(TARGET kittwin_real AND "cell_from_scene.cc" IN_LIST KITTWIN_BENCH_SOURCES)
  list(APPEND KITTWIN_BENCH_DEPS kittwin_real)
endif()
kittwin_add_library(kittwin_bench SOURCES ${KITTWIN_BENCH_SOURCES} DEPS ${KITTWIN_BENCH_DEPS})
if(TARGET kittwin_real AND "cell_from_scene.cc" IN_LIST KITTWIN_BENCH_SOURCES)
  target_compile_definitions(kittwin_bench PRIVATE KITTWIN_HAVE_REAL=1)
endif()
if("sim_runner.cc" IN_LIST KITTWIN_BENCH_SOURCES)
  target_compile_definitions(kittwin_bench PUBLIC KITTWIN_HAVE_SIM_BENCH=1)
endif()
if("sim_suite.cc" IN_LIST KITTWIN_BENCH_SOURCES)
  target_compile_definitions(kittwin_bench PUBLIC KITTWIN_HAVE_SUITE=1)
endif()
