# kittwin_bench: the benchmark machinery (records, results files, shards, workers, merge, report).
kittwin_add_library(kittwin_bench
  SOURCES attempt_record.cc results_log.cc summary.cc svg_plot.cc results_files.cc progress.cc
          runner.cc bench_cli.cc
  DEPS kittwin_common nlohmann_json::nlohmann_json CLI11::CLI11)
