// `kittwin parts generate` / `check` and `--parts` as a user meets them: bad command lines exit
// 2 naming the option and value, the same command writes the same file, `check` refuses an
// ungraspable part with its reason, and a one-iteration bench on a generated pair of parts runs
// (the box made for them; summary.json and report.md name the part-set file).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cli_case.h"

namespace kittwin::testing {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct LineCase {
  std::string args;
  int exit_code;
  std::string fragment;
};

TEST(CmdParts, BadCommandLinesExitWithTheirCodeAndMessage) {
  const fs::path dir = TempDir("parts_lines");
  const std::string out = " --out " + (dir / "set.yaml").string();
  const std::string bench = "bench --scene scenes/paper_cell.yaml --iterations 1 --progress quiet"
                            " --out " + (dir / "run").string();
  const std::vector<LineCase> cases = {
      {"parts generate --family cogs --count 3" + out, 2, "option --family: value 'cogs'"},
      {"parts generate --family gear --count 0" + out, 2, "option --count: value '0'"},
      {"parts generate --family gear --count -3" + out, 2, "option --count: value '-3'"},
      {"parts generate --family gear --count 100000" + out, 2, "option --count: value '100000'"},
      {"parts generate --family gear --count 2 --seed 12abc" + out, 2, "option --seed: value '12abc'"},
      {"parts generate --family gear --count 2 --seed -1" + out, 2, "option --seed: value '-1'"},
      {"parts check " + (dir / "none.yaml").string(), 2, "none.yaml"},
      {bench + " --parts " + (dir / "none.yaml").string(), 2, "option --parts: value '"},
      {"validate --scene scenes/paper_cell.yaml --parts " + (dir / "none.yaml").string(), 2,
       "option --parts"},
  };
  for (const LineCase& c : cases) {
    SCOPED_TRACE(c.args);
    const CliResult r = RunKittwin(c.args);
    EXPECT_EQ(r.exit_code, c.exit_code) << r.output;
    EXPECT_NE(r.output.find(c.fragment), std::string::npos) << r.output;
  }
}

TEST(CmdParts, TheSameCommandWritesTheSameFileWithItsMeshes) {
  const fs::path dir = TempDir("parts_same");
  const std::string args = "parts generate --family mixed --count 7 --seed 42 --meshes " +
                           (dir / "meshes").string() + " --out ";
  ASSERT_EQ(RunKittwin(args + (dir / "a.yaml").string()).exit_code, 0);
  ASSERT_EQ(RunKittwin(args + (dir / "b.yaml").string()).exit_code, 0);
  EXPECT_EQ(Read(dir / "a.yaml"), Read(dir / "b.yaml"));
  EXPECT_NE(Read(dir / "a.yaml").find("family: near_symmetric"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "meshes" / "gear_02.stl"));
  const CliResult check = RunKittwin("parts check " + (dir / "a.yaml").string());
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("7 parts, 0 refused"), std::string::npos) << check.output;
}

TEST(CmdParts, CheckRefusesAnUngraspablePartWithItsReason) {
  const fs::path dir = TempDir("parts_check");
  std::ofstream(dir / "big.yaml") << "parts:\n"
                                     "  - name: ok\n    height_mm: 20\n    mass_g: 40\n"
                                     "    friction: 0.45\n    rotationally_symmetric: false\n"
                                     "    outline_mm: [[0, 0], [60, 0], [60, 40], [0, 40]]\n"
                                     "  - name: plate150\n    height_mm: 20\n    mass_g: 280\n"
                                     "    friction: 0.45\n    rotationally_symmetric: false\n"
                                     "    outline_mm: [[0, 0], [150, 0], [150, 180], [0, 180]]\n";
  const CliResult r = RunKittwin("parts check " + (dir / "big.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("refused plate150: ungraspable: 150.0 mm across its principal axis"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("refused ok"), std::string::npos) << r.output;
}

TEST(CmdParts, ABenchRunsTheCellWithAGeneratedSet) {
  const fs::path dir = TempDir("parts_bench");
  const fs::path set = dir / "pair.yaml";
  ASSERT_EQ(RunKittwin("parts generate --family convex --count 2 --seed 3 --out " + set.string())
                .exit_code,
            0);
  const CliResult r =
      RunKittwin("bench --scene scenes/paper_cell.yaml --parts " + set.string() +
                 " --iterations 1 --strategy improved --pictures 0 --progress quiet --out " +
                 (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string summary = Read(dir / "run" / "summary.json");
  EXPECT_NE(summary.find("\"part_set\": \"" + set.string() + "\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("convex_01"), std::string::npos);
  EXPECT_NE(summary.find("\"attempts\": 2"), std::string::npos) << summary;
  EXPECT_NE(Read(dir / "run" / "report.md").find("parts `" + set.string() + "`"), std::string::npos);
}

}  // namespace
}  // namespace kittwin::testing
