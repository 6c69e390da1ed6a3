#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "tests/test_support.h"

namespace morphox {
namespace {

namespace fs = std::filesystem;

TEST(AtomicFile, TempPathsAreBesideThePathKeepTheExtensionAndNeverRepeat) {
  std::set<std::string> seen;
  std::vector<std::string> from_threads(4 * 250);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 250; ++i)
        from_threads[t * 250 + i] = temp_path_beside("out/dir/f.0007.exr");
    });
  }
  for (std::thread& t : threads) t.join();
  for (const std::string& temp : from_threads) {
    const fs::path p(temp);
    EXPECT_EQ(p.parent_path(), fs::path("out/dir"));
    EXPECT_EQ(p.extension(), ".exr") << temp;
    EXPECT_EQ(p.filename().string().rfind("f.0007.tmp-", 0), 0u) << temp;
    EXPECT_TRUE(seen.insert(temp).second) << "repeated: " << temp;
  }
}

TEST(AtomicFile, RenameReplacesTheTargetAndAFailedRenameRemovesTheTemp) {
  testing::TempDir dir;
  const std::string target = dir.file("frame.png");
  std::ofstream(target) << "old";
  const std::string temp = temp_path_beside(target);
  std::ofstream(temp) << "new";
  EXPECT_EQ(rename_into_place(temp, target), "");
  EXPECT_FALSE(fs::exists(temp));
  std::ifstream in(target);
  std::string text;
  in >> text;
  EXPECT_EQ(text, "new");

  // Into a folder that does not exist: an error, and the temp is gone.
  const std::string orphan = temp_path_beside(target);
  std::ofstream(orphan) << "x";
  EXPECT_NE(rename_into_place(orphan, dir.file("missing/frame.png")), "");
  EXPECT_FALSE(fs::exists(orphan));
  remove_quietly(dir.file("never-written.png"));  // no error for a missing file
}

}  // namespace
}  // namespace morphox
