# The regression gate: short benchmarks with fixed seeds against the floors in thresholds.yaml.
kittwin_add_test(regression_test SOURCES regression_test.cc
                 DEPS yaml-cpp nlohmann_json::nlohmann_json LABELS regression)
add_dependencies(regression_test kittwin)
# The longest test: COST makes ctest start it first, so the short tests fill the other core.
set_tests_properties(regression_test PROPERTIES TIMEOUT 1500 COST 1000)
