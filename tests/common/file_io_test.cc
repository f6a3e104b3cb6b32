#include "common/file_io.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace kittwin {
namespace {

TEST(FileIoTest, AtomicWriteThenRead) {
  const auto dir = std::filesystem::temp_directory_path() / "kittwin_file_io_test";
  EnsureDirectory(dir / "a" / "b");
  WriteFileAtomic(dir / "a" / "b" / "x.txt", "hello\n");
  EXPECT_EQ(ReadTextFile(dir / "a" / "b" / "x.txt"), "hello\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "a" / "b" / "x.txt.tmp"));
  std::filesystem::remove_all(dir);
}

TEST(FileIoTest, MissingFileNamesThePath) {
  try {
    ReadTextFile("/nonexistent/kittwin.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/kittwin.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace kittwin
