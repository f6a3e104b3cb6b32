// `kittwin suite`: a suite of 2 generated sets x 1 iteration x 2 parts end to end; the same suite
// as two shards merged gives the same suite.json byte for byte (so does a second run: the shards
// run afresh); --resume after a set's summary.json is removed gives it again; bad command lines
// exit 2 naming the option and value.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cli_case.h"

namespace kittwin::testing {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// tests/scenes/minimal.yaml without its test-only vision keys: quick iterations.
fs::path Scene(const fs::path& dir) {
  return WriteScene("tests/scenes/minimal.yaml", {{"  nested: {a: 1, b: [0.1, 0.2, 0.3]}\n", ""}},
                    dir, "cell.yaml");
}

std::string SuiteArgs(const fs::path& scene) {
  return "suite --scene " + scene.string() +
         " --sets 2 --set-seed 40 --iterations 1 --count 2 --strategy paper --progress quiet ";
}

TEST(CmdSuite, TwoSetsRunShardedMergedAndResumedToTheSameSuiteJson) {
  const fs::path dir = TempDir("suite_run");
  const std::string args = SuiteArgs(Scene(dir));
  const CliResult one = RunKittwin(args + "--out " + (dir / "one").string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  for (const char* f : {"suite.json", "suite.md", "suite-run.json", "plots/rate_by_family.svg",
                        "sets/set-40.yaml", "sets/set-41.yaml", "set-40/summary.json",
                        "set-41/report.md"}) {
    EXPECT_TRUE(fs::exists(dir / "one" / f)) << f;
  }
  const std::string json = Read(dir / "one/suite.json");
  EXPECT_NE(json.find("\"attempts\": 4"), std::string::npos) << json;
  EXPECT_NE(Read(dir / "one/sets/set-40.yaml").find("family:"), std::string::npos);
  const std::string md = Read(dir / "one/suite.md");
  EXPECT_NE(md.find("## Worst sets"), std::string::npos);
  // Rates per family come from the parts files' family keys (mixed: convex, then gear).
  EXPECT_NE(md.find("| convex | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| gear | 2 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("(none)"), std::string::npos) << md;
  const CliResult again = RunKittwin(args + "--out " + (dir / "one").string());
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.output.find("holds a suite already"), std::string::npos) << again.output;

  for (const char* k : {"0", "1"}) {
    const CliResult r = RunKittwin(args + "--shard " + k + "/2 --out " + (dir / "shard-").string() + k);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const CliResult m = RunKittwin("suite --merge " + (dir / "shard-0").string() + " " +
                                 (dir / "shard-1").string() + " --out " + (dir / "merged").string());
  ASSERT_EQ(m.exit_code, 0) << m.output;
  EXPECT_EQ(json, Read(dir / "merged/suite.json"));
  EXPECT_EQ(Read(dir / "one/suite.md"), Read(dir / "merged/suite.md"));
  // One shard alone merges with a missing set: exit 4.
  EXPECT_EQ(RunKittwin("suite --merge " + (dir / "shard-0").string() + " --out " +
                       (dir / "half").string()).exit_code, 4);

  fs::remove(dir / "one/set-41/summary.json");
  const CliResult resumed = RunKittwin(args + "--resume --out " + (dir / "one").string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("set 40 finished already"), std::string::npos) << resumed.output;
  EXPECT_EQ(json, Read(dir / "one/suite.json"));
  fs::remove_all(dir);
}

struct LineCase {
  std::string args;
  std::string fragment;
};

TEST(CmdSuite, BadCommandLinesExit2NamingTheOptionAndValue) {
  const fs::path dir = TempDir("suite_lines");
  const fs::path scene = Scene(dir);
  const std::string good = "suite --scene " + scene.string() + " --iterations 1 --progress quiet ";
  const std::string out = " --out " + (dir / "s").string();
  fs::create_directories(dir / "bench");
  std::ofstream(dir / "bench/run.json") << "{}\n";
  const std::vector<LineCase> cases = {
      {good + "--sets 0 --set-seed 1" + out, "option --sets: value 0"},
      {good + "--sets -3 --set-seed 1" + out, "option --sets: value -3"},
      {good + "--sets two --set-seed 1" + out, "--sets"},
      {good + "--sets 2 --set-seed -1" + out, "option --set-seed: value '-1'"},
      {good + "--sets 2 --set-seed 12abc" + out, "option --set-seed: value '12abc'"},
      {good + "--sets 2 --set-seed 18446744073709551615" + out, "option --set-seed: value"},
      {good + "--sets 2" + out, "option --set-seed: required"},
      {good + "--sets 2 --set-seed 1 --family nosuch" + out, "option --family: value 'nosuch'"},
      {good + "--sets 2 --set-seed 1 --strategy nosuch" + out, "nosuch"},
      {good + "--sets 2 --set-seed 1 --count 0" + out, "option --count: value 0"},
      {good + "--sets 2 --set-seed 1 --shard 2/2" + out, "option --shard: value '2/2'"},
      {"suite --sets 2 --set-seed 1 --iterations 1" + out, "option --scene: required"},
      {good + "--sets 2 --set-seed 1 --out " + (dir / "bench").string(), "holds a bench run"},
      {"suite --merge " + (dir / "nothing").string() + out, "suite-run.json: not found"},
  };
  for (const LineCase& c : cases) {
    SCOPED_TRACE(c.args);
    const CliResult r = RunKittwin(c.args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(c.fragment), std::string::npos) << r.output;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace kittwin::testing
