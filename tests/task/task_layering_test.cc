// The no-ground-truth rule, checked on the sources: nothing in src/task includes physics, render,
// scene, a hardware backend or the benchmark (CMake also refuses to link them: src/task/CMakeLists.txt).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace {

TEST(TaskLayering, NoSourceIncludesGroundTruthOrABackend) {
  const std::filesystem::path dir = std::filesystem::path(KITTWIN_SOURCE_DIR) / "src" / "task";
  const std::regex forbidden(
      R"(#\s*include\s*["<](physics|render|scene|bench|sim|real|replay|bullet|BulletCollision|BulletDynamics|LinearMath)/|btBulletDynamicsCommon|btBulletCollisionCommon)");
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const auto ext = e.path().extension();
    if (ext != ".h" && ext != ".cc") continue;
    ++files;
    std::ifstream in(e.path());
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      EXPECT_FALSE(std::regex_search(line, forbidden)) << e.path() << ":" << n << ": " << line;
    }
  }
  EXPECT_GE(files, 4);
  std::ifstream cm(dir / "CMakeLists.txt");
  std::stringstream ss;
  ss << cm.rdbuf();
  const std::regex linked(R"(kittwin_(physics|render|scene|sim|real|replay|bench)\b|BULLET)");
  // The names may appear only inside the configure-time check's pattern.
  std::string text = ss.str();
  const auto check = text.find("kittwin_task_forbidden_check");
  ASSERT_NE(check, std::string::npos);
  EXPECT_FALSE(std::regex_search(text.substr(0, check), linked));
}

}  // namespace
