// The CI regression gate: runs `kittwin bench` (or `kittwin suite` for a case of generated part
// sets) for each case of tests/regression/thresholds.yaml (fixed seeds, both strategies, scenes
// with other parts) and fails with the numbers when a rate drops below its floor. The benchmark
// is the product's own command, run as a user would.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Case {
  std::string name, scene, strategy;
  int iterations = 0;
  uint64_t seed = 0;
  double min_matching = 0, min_overall = 0;
  double min_overall_at_end = 0;  // optional: the kit at the end (knocked-out parts not counted)
  int max_planner_failures = 0;
  int suite_sets = 0;  // > 0: a suite of generated sets, seeds seed .. seed + suite_sets - 1
};

std::vector<Case> Cases() {
  const YAML::Node root = YAML::LoadFile("tests/regression/thresholds.yaml");
  std::vector<Case> out;
  for (const YAML::Node& n : root["cases"]) {
    Case c;
    c.name = n["name"].as<std::string>();
    c.scene = n["scene"].as<std::string>();
    c.strategy = n["strategy"].as<std::string>();
    c.iterations = n["iterations"].as<int>();
    c.seed = n["seed"].as<uint64_t>();
    c.min_matching = n["min_matching"].as<double>();
    c.min_overall = n["min_overall"].as<double>();
    c.max_planner_failures = n["max_planner_failures"].as<int>();
    if (n["min_overall_at_end"]) c.min_overall_at_end = n["min_overall_at_end"].as<double>();
    if (n["suite_sets"]) c.suite_sets = n["suite_sets"].as<int>();
    out.push_back(c);
  }
  return out;
}

class RegressionTest : public testing::TestWithParam<Case> {};

// Runs `command` (the program and its arguments, --out added) into `out`; false with the log
// named when it fails.
testing::AssertionResult RunInto(const std::string& command, const fs::path& out) {
  fs::remove_all(out);
  fs::create_directories(out.parent_path());
  const std::string cmd = "'" + std::string(KITTWIN_BINARY_DIR) + "/kittwin' " + command +
                          " --out '" + out.string() + "' > '" + out.string() + ".log' 2>&1";
  if (std::system(cmd.c_str()) == 0) return testing::AssertionSuccess();
  return testing::AssertionFailure() << cmd << " (see " << out << ".log)";
}

nlohmann::json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  return nlohmann::json::parse(in);
}

// A suite case: placed of all attempts (planner failures count as failures) and matching.
void CheckSuite(const Case& c, const fs::path& out) {
  std::ostringstream cmd;
  cmd << "suite --scene '" << c.scene << "' --strategy " << c.strategy << " --sets "
      << c.suite_sets << " --set-seed " << c.seed << " --iterations " << c.iterations
      << " --jobs 2 --progress quiet";
  ASSERT_TRUE(RunInto(cmd.str(), out));
  const nlohmann::json s = ReadJson(out / "suite.json");
  ASSERT_FALSE(s.is_null()) << "no suite.json in " << out;
  const nlohmann::json& o = s["overall"];
  const double matching = o["matching"]["rate"].get<double>();
  const double overall = o["rate"].get<double>();
  const int planner = o["planner_failures"].get<int>();
  std::printf("%s: %d sets, matching %d/%d, placed %d/%d (%.3f), planner failures %d\n",
              c.name.c_str(), s["sets_present"].get<int>(), o["matching"]["correct"].get<int>(),
              o["matching"]["total"].get<int>(), o["placed"].get<int>(), o["attempts"].get<int>(),
              overall, planner);
  EXPECT_EQ(s["sets_present"].get<int>(), c.suite_sets);
  EXPECT_GE(matching, c.min_matching) << c.name << ": matching rate dropped below its floor";
  EXPECT_GE(overall, c.min_overall) << c.name << ": placed rate dropped below its floor";
  EXPECT_LE(planner, c.max_planner_failures) << c.name << ": more planner failures than allowed";
}

void CheckBench(const Case& c, const fs::path& out) {
  std::ostringstream cmd;
  cmd << "bench --scene '" << c.scene << "' --strategy " << c.strategy << " --iterations "
      << c.iterations << " --seed " << c.seed << " --jobs 2";
  ASSERT_TRUE(RunInto(cmd.str(), out));
  const nlohmann::json s = ReadJson(out / "summary.json");
  ASSERT_FALSE(s.is_null()) << "no summary.json in " << out;
  const double matching = s["matching"]["rate"].get<double>();
  const double overall = s["overall"]["rate"].get<double>();
  const int planner = s["planner_failures"].get<int>();
  const int broken = s["failures"]["broken"].get<int>();
  const double at_end = s["overall_at_end"]["rate"].get<double>();
  std::printf(
      "%s: matching %d/%d, overall %d/%d (%.3f), at the end %d/%d (%.3f, %d knocked out), "
      "grasp+place %d/%d, planner failures %d, failures %s\n",
      c.name.c_str(), s["matching"]["correct"].get<int>(), s["matching"]["total"].get<int>(),
      s["overall"]["success"].get<int>(), s["overall"]["attempts"].get<int>(), overall,
      s["overall_at_end"]["success"].get<int>(), s["overall_at_end"]["attempts"].get<int>(), at_end,
      s["disturbed"].get<int>(), s["grasp_place"]["success"].get<int>(),
      s["grasp_place"]["attempts"].get<int>(), planner, s["failures"].dump().c_str());
  EXPECT_EQ(s["iterations"].get<int>(), c.iterations);
  EXPECT_EQ(broken, 0) << "iterations that threw (see attempts.jsonl)";
  EXPECT_GE(matching, c.min_matching) << c.name << ": matching rate dropped below its floor";
  EXPECT_GE(overall, c.min_overall) << c.name << ": overall success dropped below its floor";
  EXPECT_GE(at_end, c.min_overall_at_end)
      << c.name
      << ": the kit at the end (placed parts still in their pockets) dropped below its floor";
  EXPECT_LE(planner, c.max_planner_failures) << c.name << ": more planner failures than allowed";
}

TEST_P(RegressionTest, RatesStayAboveTheirFloors) {
  const Case& c = GetParam();
  const fs::path out = fs::path(KITTWIN_BINARY_DIR) / "regression" / c.name;
  if (c.suite_sets > 0) CheckSuite(c, out);
  else CheckBench(c, out);
}

INSTANTIATE_TEST_SUITE_P(Cases, RegressionTest, testing::ValuesIn(Cases()),
                         [](const testing::TestParamInfo<Case>& i) { return i.param.name; });

}  // namespace
