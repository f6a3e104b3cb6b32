# Kinematics and planning benchmarks (owner: ROBOT). Numbers: docs/performance.md, "## Kinematics
# and planning". Run: build/benchmarks/planning_bench
kittwin_add_benchmark(planning_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/planning_bench.cc
                      DEPS kittwin_planning kittwin_robot)
target_include_directories(planning_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/planning)
