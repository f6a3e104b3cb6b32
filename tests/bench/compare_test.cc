// kittwin compare: two result directories side by side with Wilson 95% intervals; a directory
// without summary.json is bad input (InputError, exit 2 from the CLI, naming the file).
#include "bench/compare.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "bench/runner.h"
#include "common/error.h"
#include "common/file_io.h"
#include "synthetic_runner.h"

namespace kittwin::bench {
namespace {

namespace fs = std::filesystem;

fs::path MakeRun(const std::string& name, uint64_t seed, int iterations) {
  const fs::path d =
      fs::temp_directory_path() / ("kittwin_compare_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  BenchOptions o;
  o.info.scene = "synthetic.yaml";
  o.info.scene_name = "synthetic";
  o.info.seed = seed;
  o.info.strategy = "paper";
  o.info.iterations = iterations;
  o.info.part_names = testing::SyntheticParts();
  o.out_dir = d;
  o.progress = ProgressMode::kQuiet;
  testing::SyntheticRunner runner(seed);
  EXPECT_EQ(RunBench(o, &runner), 0);
  return d;
}

TEST(CompareTest, PutsTwoRunsSideBySideWithTheirIntervals) {
  const fs::path a = MakeRun("a", 3, 4), b = MakeRun("b", 5, 8);
  const std::string md = CompareRuns(a, b);
  const auto sa = nlohmann::json::parse(ReadTextFile(a / "summary.json"));
  const auto sb = nlohmann::json::parse(ReadTextFile(b / "summary.json"));
  for (const auto& s : {sa, sb}) {
    char cell[96];
    std::snprintf(cell, sizeof(cell), "%d/%d = %.1f %% (%.1f-%.1f)",
                  s["overall"]["success"].get<int>(), s["overall"]["attempts"].get<int>(),
                  100 * s["overall"]["rate"].get<double>(),
                  100 * s["overall"]["wilson95"][0].get<double>(),
                  100 * s["overall"]["wilson95"][1].get<double>());
    EXPECT_NE(md.find(cell), std::string::npos) << cell << "\n" << md;
  }
  EXPECT_NE(md.find("| overall | "), std::string::npos);
  EXPECT_NE(md.find("overlap"), std::string::npos) << md;  // two draws of the same generator
  for (const auto& p : testing::SyntheticParts()) EXPECT_NE(md.find("| " + p + " | "), std::string::npos);
  EXPECT_EQ(md, CompareRuns(a, b));  // deterministic
}

// A run on the paper's parts (No.1-No.7): its summary.json with the synthetic parts renamed.
fs::path AsPaperParts(const fs::path& run, const std::string& name) {
  auto s = nlohmann::json::parse(ReadTextFile(run / "summary.json"));
  nlohmann::json per_part;
  int k = 1;
  for (const auto& p : testing::SyntheticParts()) per_part["No." + std::to_string(k++)] = s["per_part"][p];
  s["per_part"] = per_part;
  const fs::path d = run.parent_path() / (run.filename().string() + name);
  fs::create_directories(d);
  WriteFileAtomic(d / "summary.json", s.dump());
  return d;
}

TEST(CompareTest, TheRealCellsColumnOnlyForThePapersParts) {
  const fs::path a = MakeRun("d", 3, 4), b = MakeRun("e", 5, 4);
  EXPECT_EQ(CompareRuns(a, b).find("real cell"), std::string::npos);
  const fs::path pa = AsPaperParts(a, "_paper"), pb = AsPaperParts(b, "_paper");
  const std::string md = CompareRuns(pa, pb);
  EXPECT_NE(md.find("| real cell (paper) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 334/350 = 95.4 % ("), std::string::npos) << md;   // Table 1
  EXPECT_NE(md.find("| 212/278 = 76.3 % ("), std::string::npos) << md;   // Table 2, overall
  EXPECT_NE(md.find("| 212/262 = 80.9 % ("), std::string::npos) << md;   // grasp + place
  EXPECT_NE(md.find("| 72 of 350 |"), std::string::npos) << md;
  for (const char* row : {"position", "angle", "mismatch"}) {  // Tables 1 and 3: 41, 9, 16
    const size_t at = md.find(std::string("| failures: ") + row + " |");
    ASSERT_NE(at, std::string::npos) << row << "\n" << md;
    const std::string line = md.substr(at, md.find('\n', at) - at);
    const std::string want = row == std::string("position") ? "| 41 |"
                             : row == std::string("angle")  ? "| 9 |"
                                                            : "| 16 |";
    EXPECT_NE(line.find(want), std::string::npos) << line;
  }
  // The twin's matching, with its interval, beside the paper's.
  const auto s = nlohmann::json::parse(ReadTextFile(pa / "summary.json"));
  const std::string matching = std::to_string(s["matching"]["correct"].get<int>()) + "/" +
                               std::to_string(s["matching"]["total"].get<int>()) + " = ";
  EXPECT_NE(md.find("| matching | " + matching), std::string::npos) << md;
}

TEST(CompareTest, ADirectoryWithoutASummaryIsBadInput) {
  const fs::path a = MakeRun("c", 3, 2);
  const fs::path none = fs::temp_directory_path() / "kittwin_compare_none";
  try {
    CompareRuns(a, none);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("kittwin_compare_none/summary.json"), std::string::npos)
        << e.what();
  }
  const std::string cmd = std::string(KITTWIN_BINARY_DIR) + "/kittwin compare " + a.string() +
                          " " + none.string() + " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  const std::string ok = std::string(KITTWIN_BINARY_DIR) + "/kittwin compare " + a.string() + " " +
                         a.string() + " > /dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(ok.c_str())), 0);
}

}  // namespace
}  // namespace kittwin::bench
