# TEST ONLY: a stand-in kittwin with synthetic iterations, so that the worker, shard, resume and
# GNU parallel paths of the benchmark machinery can be tested in seconds.
add_executable(bench_fake_kittwin fake_kittwin.cc)
set_target_properties(bench_fake_kittwin PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
target_link_libraries(bench_fake_kittwin PRIVATE kittwin_bench)

kittwin_add_test(attempt_record_test SOURCES attempt_record_test.cc DEPS kittwin_bench)
kittwin_add_test(results_log_test SOURCES results_log_test.cc DEPS kittwin_bench)
kittwin_add_test(summary_test SOURCES summary_test.cc DEPS kittwin_bench)
kittwin_add_test(scoring_test SOURCES scoring_test.cc DEPS kittwin_bench)
kittwin_add_test(iteration_pictures_test SOURCES iteration_pictures_test.cc DEPS kittwin_bench)
kittwin_add_test(timed_ports_test SOURCES timed_ports_test.cc DEPS kittwin_bench)
kittwin_add_test(svg_plot_test SOURCES svg_plot_test.cc DEPS kittwin_bench)
kittwin_add_test(progress_test SOURCES progress_test.cc DEPS kittwin_bench)
kittwin_add_test(results_files_test SOURCES results_files_test.cc DEPS kittwin_bench)
kittwin_add_test(bench_cli_test SOURCES bench_cli_test.cc DEPS kittwin_bench)
kittwin_add_test(runner_test SOURCES runner_test.cc DEPS kittwin_bench)
add_dependencies(runner_test bench_fake_kittwin)
kittwin_add_test(bench_parallel_test SOURCES bench_parallel_test.cc DEPS kittwin_common
                 LABELS integration)
add_dependencies(bench_parallel_test bench_fake_kittwin)
if(TARGET kittwin_real_test_sim_peers AND EXISTS ${PROJECT_SOURCE_DIR}/src/bench/real_runner.cc)
  kittwin_add_test(real_runner_test SOURCES real_runner_test.cc
                   DEPS kittwin_bench kittwin_real_test_sim_peers LABELS integration)
  add_dependencies(real_runner_test kittwin)
endif()
kittwin_add_test(compare_test SOURCES compare_test.cc DEPS kittwin_bench)
if(TARGET kittwin)
  add_dependencies(compare_test kittwin)
endif()
if(TARGET kittwin_sim)  # the generator is built with the simulated cell's sources
  kittwin_add_test(part_generator_test SOURCES part_generator_test.cc DEPS kittwin_bench)
endif()
