# Google Benchmark programs: speed goals live here, never in tests (docs/performance.md).
# kittwin_add_benchmark(NAME SOURCES ... DEPS ...)
function(kittwin_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  kittwin_use_pch(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE KITTWIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

# Each owner adds its benchmark in a file of its own, included here if present.
file(GLOB _bench_cmake ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${_bench_cmake})
  include(${f})
endforeach()
