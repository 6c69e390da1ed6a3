#include "core/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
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

// A pid that no process has: a child that has exited and been reaped.
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

// temp_path_beside(path) as the process `pid` on this machine would name it.
std::string temp_of_pid(const std::string& path, pid_t pid) {
  std::string temp = temp_path_beside(path);
  const std::string own = std::string("-").append(std::to_string(::getpid())).append("-");
  const std::size_t at = temp.rfind(own);
  EXPECT_NE(at, std::string::npos) << temp;
  return temp.replace(at, own.size(), std::string("-").append(std::to_string(pid)).append("-"));
}

TEST(AtomicFile, OrphanedTempFilesAreOnlyThoseOfDeadWritersOnThisMachineForTheGivenPaths) {
  testing::TempDir dir;
  const std::string f1 = dir.file("out/f.0001.png"), f2 = dir.file("out/f.0002.png");
  const std::string other = dir.file("out/f.0003.png"), g1 = dir.file("out/g.0001.png");
  fs::create_directories(dir.path() / "out");
  const pid_t gone = dead_pid();
  // This machine's name as temp names give it: `f.tmp-HOST~NAMESPACE-PID-…`.
  const std::string ours = fs::path(temp_path_beside("f.png")).filename().string();
  const std::string host = ours.substr(6, ours.find('~') - 6);
  ASSERT_EQ(ours.rfind("f.tmp-", 0), 0u) << ours;
  const std::vector<std::string> orphans{temp_of_pid(f1, gone), temp_of_pid(f2, gone)};
  const std::vector<std::string> kept{
      temp_path_beside(f1),          // this (live) process
      temp_of_pid(f2, ::getppid()),  // another live process
      temp_of_pid(other, gone),      // a dead writer, but of a frame not asked about
      temp_of_pid(g1, gone),         // likewise: another sequence's frame
      // A dead pid in an older format (no host), on another machine, and on this machine in
      // another pid namespace (a container): none can be checked from here.
      dir.file("out/f.0001.tmp-" + std::to_string(gone) + "-00000000deadbeef.png"),
      dir.file("out/f.0001.tmp-elsewhere-" + std::to_string(gone) + "-00000000deadbeef.png"),
      dir.file("out/f.0001.tmp-" + host + "~1-" + std::to_string(gone) + "-00000000deadbeef.png"),
      dir.file("out/f.0001.tmp-x.png"),  // not a temp name
      f1,                                // the frame itself
  };
  for (const std::string& p : orphans) std::ofstream(p) << "partial";
  for (const std::string& p : kept) std::ofstream(p) << "x";

  std::vector<std::string> expected = orphans;
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(orphaned_temp_files({f1, f2, dir.file("missing/f.0001.png")}), expected);
  EXPECT_TRUE(orphaned_temp_files({other}).size() == 1u);
  EXPECT_TRUE(orphaned_temp_files({dir.file("out/h.0001.png")}).empty());
}

}  // namespace
}  // namespace morphox
