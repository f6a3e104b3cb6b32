// TEST ONLY: runs the kittwin program on one command line and checks its exit code and message;
// writes variants of a good scene (text replaced, paths made absolute) for the broken cases.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace kittwin::testing {

struct CliResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

/// Runs `KITTWIN_BINARY_DIR/kittwin args` from the source directory.
CliResult RunKittwin(const std::string& args);

/// A text edit of a scene: every `from` replaced by `to` (from must occur), or `to` appended
/// when `from` is empty.
struct Edit {
  std::string from, to;
};

/// Writes `scene` (relative to the source directory) with its relative paths made absolute and
/// `edits` applied into `dir/name`; returns the path.
std::filesystem::path WriteScene(const std::string& scene, const std::vector<Edit>& edits,
                                 const std::filesystem::path& dir, const std::string& name);

/// A fresh temporary directory for this test program.
std::filesystem::path TempDir(const std::string& name);

}  // namespace kittwin::testing
