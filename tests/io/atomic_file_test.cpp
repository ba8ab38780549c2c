#include <filesystem>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <groundhog/io/atomic_file.h>

namespace groundhog::io {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A write replaces the whole file and leaves no temporary beside it.
TEST(AtomicFile, ReplacesTheFileAndLeavesNoTemporary) {
  const fs::path dir = fresh_dir("groundhog_atomic_replace");
  write_file_atomically(dir / "a.txt", "old content that is longer");
  write_file_atomically(dir / "a.txt", "new");
  EXPECT_EQ(read_file(dir / "a.txt"), "new");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

// A write that cannot happen throws, names the file, and leaves the old file as it was.
TEST(AtomicFile, FailedWriteKeepsTheOldFile) {
  const fs::path dir = fresh_dir("groundhog_atomic_fail");
  write_file_atomically(dir / "a.txt", "old");
  fs::create_directories(dir / "b.txt");  // a directory cannot be renamed over
  EXPECT_THROW(write_file_atomically(dir / "b.txt", "x"), std::runtime_error);
  EXPECT_EQ(read_file(dir / "a.txt"), "old");
  try {
    write_file_atomically(dir / "missing" / "c.txt", "x");
    FAIL() << "wrote into a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("c.txt"));
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);
}

}  // namespace
}  // namespace groundhog::io
