# Physics and simulated hardware benchmarks (docs/performance.md, "Physics and simulated hardware").
if(TARGET kittwin_sim)
  kittwin_add_benchmark(physics_step_benchmark SOURCES physics_step_benchmark.cc DEPS kittwin_sim)
  target_compile_definitions(physics_step_benchmark PRIVATE KITTWIN_BINARY_DIR="${CMAKE_BINARY_DIR}")
endif()
