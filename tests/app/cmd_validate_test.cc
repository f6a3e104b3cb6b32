// `kittwin validate` refuses what a run would refuse or run wrongly: a table of broken variants of
// tests/scenes/other_parts.yaml, each with exit code 2, fragments its message must hold and one
// it must not. The good scene itself validates (exit 0).
#include <gtest/gtest.h>

#include <fstream>

#include "cli_case.h"

namespace kittwin::testing {
namespace {

namespace fs = std::filesystem;

struct SceneCase {
  const char* name;
  std::vector<Edit> edits;
  std::vector<std::string> must_contain;
  std::string must_not_contain = "";
};

const std::string kBase = "tests/scenes/other_parts.yaml";
const std::string kSrc = KITTWIN_SOURCE_DIR;

std::vector<SceneCase> Cases(const fs::path& dir) {
  // A URDF cut in half.
  std::ifstream in(kSrc + "/assets/robots/ur10.urdf");
  std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(dir / "truncated.urdf") << urdf.substr(0, urdf.size() / 2);
  const std::string truncated = (dir / "truncated.urdf").string();
  return {
      {"vision_unknown",
       {{"  near_cut_m: 0.55\n", "  near_cut_m: 0.55\n  nearcut_m: 0.5\n"}},
       {"vision", "nearcut_m"}},
      {"strategy_unknown", {{"", "strategy:\n  max_grasp: 3\n"}}, {"strategy", "max_grasp"}},
      {"step_text", {{"", "physics:\n  step_s: fast\n"}}, {"step_s", "fast"}},
      {"step_inf", {{"", "physics:\n  step_s: inf\n"}}, {"step_s", "inf"}},
      {"step_zero", {{"", "physics:\n  step_s: 0\n"}}, {"step_s", "value 0 is outside"}},
      {"step_negative", {{"", "physics:\n  step_s: -0.004\n"}}, {"step_s", "-0.004"}},
      {"near_cut_text", {{"near_cut_m: 0.55", "near_cut_m: abc"}}, {"near_cut_m", "abc"}},
      {"arm_not_urdf", {{kSrc + "/assets/robots/ur10.urdf", "/etc/passwd"}}, {"/etc/passwd"}},
      {"arm_truncated", {{kSrc + "/assets/robots/ur10.urdf", truncated}}, {"truncated.urdf"}},
      {"gripper_as_arm",
       {{"ur10.urdf", "robotiq_3f.urdf"}},
       {"robot.arm_urdf", "robotiq_3f.urdf", "not a 6-joint arm"}},
      {"parts_area_small",
       {{"x_m: [0.40, 0.80]", "x_m: [0.40, 0.56]"}, {"y_m: [-0.65, -0.20]", "y_m: [-0.65, -0.49]"}},
       {"parts_area", "could not place the 5 parts"}},
      {"parts_area_out_of_view",
       {{"x_m: [0.40, 0.80]", "x_m: [1.00, 1.34]"}},
       {"parts_area", "outside the image", "parts_overview"}},
      {"parts_area_out_of_reach",
       {{"x_m: [0.40, 0.80]", "x_m: [1.00, 1.34]"},
        {"y_m: [-0.65, -0.20]", "y_m: [-0.79, -0.45]"},
        {"name: parts_overview", "name: unused_view"}},
       {"reach"}},
      {"areas_overlap",
       {{"y_m: [0.15, 0.60]", "y_m: [-0.30, 0.60]"}},
       {"box_area", "overlaps parts_area"}},
      {"duplicate_key",
       {{"seed: 11\n", "seed: 11\nseed: 7\n"}},
       {":5:", "'seed' is given twice", "first at line 4"}},
      {"missing_fx",
       {{"  fx_px: 583\n", ""}},
       {"camera", "required key 'fx_px' is missing"},
       "misspelt"},
      {"oversized",
       {{"", "# " + std::string(5 << 20, 'x') + "\n"}},
       {"bytes", "more than a scene"}},
  };
}

TEST(CmdValidate, BrokenScenesExitTwoWithTheirMessage) {
  const fs::path dir = TempDir("validate");
  for (const SceneCase& c : Cases(dir)) {
    SCOPED_TRACE(c.name);
    const fs::path scene = WriteScene(kBase, c.edits, dir, std::string(c.name) + ".yaml");
    const CliResult r = RunKittwin("validate --scene " + scene.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    for (const std::string& s : c.must_contain)
      EXPECT_NE(r.output.find(s), std::string::npos) << "'" << s << "' not in: " << r.output;
    if (!c.must_not_contain.empty()) {
      EXPECT_EQ(r.output.find(c.must_not_contain), std::string::npos) << r.output;
    }
  }
  // The same scene unedited validates.
  const CliResult good =
      RunKittwin("validate --scene " + WriteScene(kBase, {}, dir, "good.yaml").string());
  EXPECT_EQ(good.exit_code, 0) << good.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace kittwin::testing
