// One broken scene per failure kind: LoadScene's message names the file, the key and the value,
// and `kittwin validate` prints it and exits with code 2.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/error.h"
#include "scene/scene.h"

namespace kittwin::scene {
namespace {

struct Case {
  const char* file;                       // in tests/scenes/broken/
  std::vector<std::string> must_contain;  // key path, value, what is wrong
};

const std::vector<Case> kCases = {
    {"unknown_key.yaml", {":52:", "camera.fov_deg", "unknown key", "'58'"}},
    {"wrong_type.yaml", {":23:", "parts[1].height_mm", "'tall'", "not a number"}},
    {"missing_file.yaml",
     {":7:", "robot.arm_urdf", "'../../../assets/robots/no_such_arm.urdf'", "does not exist"}},
    {"out_of_range.yaml", {":36:", "box.clearance_mm", "'80'", "outside [0, 50]"}},
    {"missing_key.yaml", {"camera", "required key 'fy_px' is missing"}},
    {"malformed.yaml", {"malformed YAML"}},
    {"missing_mesh.yaml", {"parts[1].mesh", "'meshes/no_such_part.stl'", "does not exist"}},
    {"bad_outline.yaml", {"parts[0].outline_mm", "not a usable outline", "intersects itself"}},
    {"misspelt_key.yaml", {"parts[0]", "required key 'height_mm' is missing", "heigth_mm", "'20'"}},
};

std::string Path(const Case& c) { return std::string("tests/scenes/broken/") + c.file; }

TEST(BrokenScenesTest, LoadSceneNamesFileKeyAndValue) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.file);
    try {
      LoadScene(Path(c));
      ADD_FAILURE() << "loaded a broken scene";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(Path(c)), std::string::npos) << msg;
      for (const std::string& s : c.must_contain)
        EXPECT_NE(msg.find(s), std::string::npos) << "'" << s << "' not in: " << msg;
    }
  }
}

TEST(BrokenScenesTest, ValidateExitsTwoWithTheMessage) {
  const std::string program = KITTWIN_BINARY_DIR "/kittwin";
  ASSERT_TRUE(std::filesystem::exists(program)) << program;
  const auto err = std::filesystem::temp_directory_path() /
                   ("kittwin_broken_" + std::to_string(::getpid()) + ".txt");
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.file);
    const std::string cmd =
        program + " validate --scene " + Path(c) + " > /dev/null 2> " + err.string();
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2);
    std::ifstream in(err);
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_NE(ss.str().find("kittwin: error: " + Path(c)), std::string::npos) << ss.str();
    for (const std::string& s : c.must_contain)
      EXPECT_NE(ss.str().find(s), std::string::npos) << ss.str();
  }
  // And a good scene validates with exit code 0.
  EXPECT_EQ(std::system(
                (program + " validate --scene tests/scenes/other_parts.yaml > /dev/null").c_str()),
            0);
  std::filesystem::remove(err);
}

}  // namespace
}  // namespace kittwin::scene
