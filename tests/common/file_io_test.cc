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

// A full disk (the temporary file is /dev/full): the error names the file and no .tmp is left.
TEST(FileIoTest, AFailedWriteNamesTheFileAndLeavesNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / "kittwin_file_io_full";
  std::filesystem::remove_all(dir);
  EnsureDirectory(dir);
  std::filesystem::create_symlink("/dev/full", dir / "x.json.tmp");
  try {
    WriteFileAtomic(dir / "x.json", std::string(1 << 16, 'x'));
    FAIL() << "the write to /dev/full succeeded";
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "x.json").string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(dir / "x.json.tmp")));
  EXPECT_FALSE(std::filesystem::exists(dir / "x.json"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kittwin
