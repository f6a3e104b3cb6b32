# tools/bench-slurm.sh on a real single-node Slurm (skipped, code 77, without slurm-wlm + munge).
if(TARGET bench_fake_kittwin)
  add_test(NAME bench_slurm_test
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_slurm_test.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/tests/bench_fake_kittwin
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # Mostly waiting (Slurm holds a requeued job back about two minutes): it runs beside the other
  # tests, and starts early (COST) so that its wait overlaps their work.
  set_tests_properties(bench_slurm_test PROPERTIES LABELS integration SKIP_RETURN_CODE 77
                       TIMEOUT 600 COST 200)
endif()
