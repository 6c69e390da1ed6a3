#include "core/temp_registry.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/atomic_file.h"
#include "morphox/files.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

namespace fs = std::filesystem;

// A temp name is registered from the moment it is handed out until it is renamed into place
// or removed, whichever way the write ends.
TEST(TempRegistry, TempNamesAreRegisteredUntilRenamedOrRemoved) {
  testing::TempDir dir;
  const std::size_t before = registered_temp_files();
  const std::string kept = temp_path_beside(dir.file("a.png"));
  const std::string dropped = temp_path_beside(dir.file("b.png"));
  EXPECT_EQ(registered_temp_files(), before + 2);
  std::ofstream(kept) << "a";
  std::ofstream(dropped) << "b";
  EXPECT_EQ(rename_into_place(kept, dir.file("a.png")), "");
  EXPECT_EQ(registered_temp_files(), before + 1);
  remove_quietly(dropped);
  EXPECT_EQ(registered_temp_files(), before);
  // A failed rename removes the temp file and unregisters it too.
  const std::string failed = temp_path_beside(dir.file("c.png"));
  std::ofstream(failed) << "c";
  EXPECT_NE(rename_into_place(failed, dir.file("no such folder/c.png")), "");
  EXPECT_FALSE(fs::exists(failed));
  EXPECT_EQ(registered_temp_files(), before);
}

// What a signal's watchdog does before _exit: every temp file being written goes, complete
// files under their final names stay, a writer process is killed, and no temp name can be
// taken afterwards. Run in a child process, which abandon_temp_files leaves unable to write.
TEST(TempRegistry, AbandoningRemovesEveryTempFileAndKillsTheWriters) {
  testing::TempDir dir;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string a = temp_path_beside(dir.file("a.png"));
    const std::string b = temp_path_beside(dir.file("sub/b.exr"));
    fs::create_directories(dir.path() / "sub");
    std::ofstream(a) << "partial";
    std::ofstream(b) << "partial";
    const std::string done = temp_path_beside(dir.file("done.png"));
    std::ofstream(done) << "complete";
    rename_into_place(done, dir.file("done.png"));
    const pid_t writer = ::fork();
    if (writer == 0) {
      ::pause();
      ::_exit(0);
    }
    register_temp_writer(writer);
    const std::size_t removed = abandon_temp_files();
    int status = 0;
    const bool killed = ::waitpid(writer, &status, 0) == writer && WIFSIGNALED(status) &&
                        WTERMSIG(status) == SIGKILL;
    const bool ok = removed == 2 && !fs::exists(a) && !fs::exists(b) &&
                    fs::exists(dir.file("done.png")) && killed;
    ::_exit(ok ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(testing::slurp(dir.file("done.png")), "complete");
}

}  // namespace
}  // namespace morphox
