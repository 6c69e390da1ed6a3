// write_file_atomically (include/morphox/files.h): the whole file or the old one, never a part,
// and no temp file left behind.
#include "morphox/files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "tests/test_support.h"

namespace morphox {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::size_t files_in(const std::filesystem::path& dir) {
  return std::size_t(std::distance(std::filesystem::directory_iterator(dir), {}));
}

TEST(ApiFiles, WritesAndReplacesWhole) {
  const testing::TempDir dir;
  write_file_atomically(dir.file("cage.txt"), "0 0\n1 0\n");
  EXPECT_EQ(slurp(dir.file("cage.txt")), "0 0\n1 0\n");
  const std::string bytes("a\0b", 3);
  write_file_atomically(dir.file("cage.txt"), bytes);
  EXPECT_EQ(slurp(dir.file("cage.txt")), bytes);
  EXPECT_EQ(files_in(dir.path()), 1u);
}

TEST(ApiFiles, AFolderThatDoesNotExistIsNamed) {
  const testing::TempDir dir;
  const std::string path = dir.file("missing/cage.txt");
  try {
    write_file_atomically(path, "x");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write '" + path + "': No such file or directory");
  }
  EXPECT_EQ(files_in(dir.path()), 0u);
}

}  // namespace
}  // namespace morphox
