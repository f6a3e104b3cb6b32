// File helpers: whole-file reads with clear errors, atomic writes (write to a temporary file, then
// rename) so that a killed run never leaves a half-written results file, and directory creation.
#pragma once

#include <filesystem>
#include <string>

namespace kittwin {

/// Reads a whole file; throws InputError naming the path if it cannot be read.
std::string ReadTextFile(const std::filesystem::path& path);

/// Writes `contents` to `path` atomically; throws RuntimeFailure on failure.
void WriteFileAtomic(const std::filesystem::path& path, const std::string& contents);

/// Creates `dir` and its parents; throws InputError if it exists as a file or cannot be made.
void EnsureDirectory(const std::filesystem::path& dir);

}  // namespace kittwin
