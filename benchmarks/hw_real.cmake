# Real cell protocols (HW): latency of the clients against the test peers on 127.0.0.1.
if(TARGET kittwin_real_test_peers)
  kittwin_add_benchmark(hw_real_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/hw_real_bench.cc
                        DEPS kittwin_real_test_peers)
endif()
