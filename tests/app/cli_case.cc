#include "cli_case.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace kittwin::testing {

namespace fs = std::filesystem;

std::filesystem::path TempDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("kittwin_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

CliResult RunKittwin(const std::string& args) {
  static const fs::path out = TempDir("output") / "out.txt";
  const std::string cmd =
      std::string(KITTWIN_BINARY_DIR) + "/kittwin " + args + " > " + out.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(out);
  std::stringstream ss;
  ss << in.rdbuf();
  r.output = ss.str();
  return r;
}

fs::path WriteScene(const std::string& scene, const std::vector<Edit>& edits, const fs::path& dir,
                    const std::string& name) {
  std::ifstream in(scene);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string src = KITTWIN_SOURCE_DIR;
  const std::vector<Edit> absolute = {{"../../assets/", src + "/assets/"},
                                      {"../assets/", src + "/assets/"},
                                      {"mesh: meshes/", "mesh: " + src + "/tests/scenes/meshes/"}};
  auto replace = [&](const Edit& e, bool required) {
    if (e.from.empty()) {
      text += e.to;
      return;
    }
    size_t at = text.find(e.from);
    if (at == std::string::npos && required) throw std::runtime_error("no '" + e.from + "'");
    for (; at != std::string::npos; at = text.find(e.from, at + e.to.size()))
      text.replace(at, e.from.size(), e.to);
  };
  for (const Edit& e : absolute) replace(e, false);
  for (const Edit& e : edits) replace(e, true);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

}  // namespace kittwin::testing
