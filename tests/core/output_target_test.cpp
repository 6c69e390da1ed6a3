#include "core/output_target.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "morphox/files.h"
#include "tests/special_files.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

namespace fs = std::filesystem;
using testing::file_type;
using testing::staged_temp_files;
using testing::temp_files_under;

// write_file_atomically's message for `path`, or "" if it wrote.
std::string write_error(const std::string& path, const std::string& bytes) {
  try {
    write_file_atomically(path, bytes);
    return "";
  } catch (const std::runtime_error& e) {
    return e.what();
  }
}

std::string contents(const std::string& path) {
  return testing::slurp(path);
}

// Encodes `bytes` as an encoder that seeks would (StagedOutput not sequential): into the
// staged temp file, then commit. Returns commit's problem.
std::string write_staged(const std::string& path, const std::string& bytes) {
  StagedOutput output(path, /*sequential=*/false);
  EXPECT_EQ(output.problem(), "");
  std::ofstream(output.write_path(), std::ios::binary) << bytes;
  const std::string problem = output.commit();
  EXPECT_FALSE(fs::exists(output.write_path())) << output.write_path();
  return problem;
}

TEST(OutputTarget, RegularFilesAndMissingOnesAreFilesWrittenBesideThemselves) {
  testing::TempDir dir;
  std::ofstream(dir.file("old.txt")) << "old";
  for (const std::string& path : {dir.file("old.txt"), dir.file("new.txt")}) {
    const OutputTarget t = classify_output_path(path);
    EXPECT_EQ(t.kind, OutputKind::file);
    EXPECT_EQ(t.final_path, path);
    EXPECT_EQ(t.problem, "");
    EXPECT_EQ(write_error(path, "new"), "");
    EXPECT_EQ(contents(path), "new");
  }
  EXPECT_EQ(temp_files_under(dir.path()), std::vector<std::string>{});
}

// /dev/null's numbers in a temp folder: written in place, still a device afterwards.
TEST(OutputTarget, ACharacterDeviceIsWrittenInPlaceNeverRenamedOver) {
  testing::TempDir dir;
  const std::string node = dir.file("null");
  if (const int e = testing::make_null_device(node); e != 0) {
    GTEST_SKIP() << "mknod needs root: " << std::strerror(e);
  }
  EXPECT_EQ(classify_output_path(node).kind, OutputKind::stream);
  EXPECT_EQ(write_error(node, "text\n"), "");
  EXPECT_EQ(file_type(node), S_IFCHR);
  EXPECT_EQ(write_staged(node, "encoded"), "");
  EXPECT_EQ(file_type(node), S_IFCHR);
  EXPECT_EQ(temp_files_under(dir.path()), std::vector<std::string>{});
  EXPECT_EQ(staged_temp_files(), std::vector<std::string>{});
}

TEST(OutputTarget, AFifoReceivesTheBytesInPlaceFromEitherWriter) {
  testing::TempDir dir;
  const std::string fifo = dir.file("pipe.txt");
  std::string big(300000, 'x');  // several times a pipe's buffer
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = char('a' + i % 26);
  {
    testing::FifoReader reader(fifo);
    ASSERT_TRUE(reader.ok());
    EXPECT_EQ(classify_output_path(fifo).kind, OutputKind::stream);
    EXPECT_EQ(write_error(fifo, big), "");
    EXPECT_EQ(reader.bytes(), big);
    EXPECT_EQ(file_type(fifo), S_IFIFO);
  }
  fs::remove(fifo);
  {
    testing::FifoReader reader(fifo);
    ASSERT_TRUE(reader.ok());
    EXPECT_EQ(write_staged(fifo, big), "");  // staged in the temp folder, then copied
    EXPECT_EQ(reader.bytes(), big);
    EXPECT_EQ(file_type(fifo), S_IFIFO);
  }
  EXPECT_EQ(temp_files_under(dir.path()), std::vector<std::string>{});
  EXPECT_EQ(staged_temp_files(), std::vector<std::string>{});
}

// Refused, the path and what it is named; nothing written or left.
void expect_refused(const testing::TempDir& dir, const std::string& path, const std::string& what,
                    mode_t type) {
  const std::string expected = "cannot write '" + path + "': " + what +
                               " (outputs are regular files, character devices such as "
                               "/dev/null, or FIFOs)";
  EXPECT_EQ(classify_output_path(path).problem, expected);
  EXPECT_EQ(write_error(path, "x"), expected);
  const StagedOutput staged(path, false);
  EXPECT_EQ(staged.problem(), expected);
  EXPECT_EQ(staged.write_path(), "");
  EXPECT_EQ(file_type(path), type) << path;
  EXPECT_EQ(temp_files_under(dir.path()), std::vector<std::string>{});
}

TEST(OutputTarget, ABlockDeviceIsRefused) {
  testing::TempDir dir;
  const std::string node = dir.file("disk");
  // A loop device's numbers; the node need not have a device behind it to be refused.
  if (const int e = testing::make_device(node, S_IFBLK, 7, 200); e != 0) {
    GTEST_SKIP() << "mknod needs root: " << std::strerror(e);
  }
  expect_refused(dir, node, "it is a block device", S_IFBLK);
}

TEST(OutputTarget, ASocketIsRefused) {
  testing::TempDir dir;
  const std::string path = dir.file("s.sock");
  const testing::BoundSocket socket(path);
  ASSERT_TRUE(socket.ok()) << std::strerror(errno);
  expect_refused(dir, path, "it is a socket", S_IFSOCK);
}

TEST(OutputTarget, ADirectoryIsRefusedAndKeepsWhatItHolds) {
  testing::TempDir dir;
  fs::create_directories(dir.file("frames/inside"));
  expect_refused(dir, dir.file("frames"), "it is a directory", S_IFDIR);
  EXPECT_TRUE(fs::is_directory(dir.file("frames/inside")));
}

TEST(OutputTarget, ALinkToARegularFileStaysALinkAndItsTargetIsReplaced) {
  testing::TempDir dir;
  fs::create_directories(dir.file("frames"));
  std::ofstream(dir.file("frames/f.0042.png")) << "old";
  fs::create_symlink("frames/f.0042.png", dir.file("latest.png"));
  const OutputTarget t = classify_output_path(dir.file("latest.png"));
  EXPECT_EQ(t.kind, OutputKind::file);
  EXPECT_EQ(t.final_path, dir.file("frames/f.0042.png"));
  {
    // The temp file goes beside the target, so that the rename stays in its folder.
    const StagedOutput staged(dir.file("latest.png"), false);
    EXPECT_EQ(fs::path(staged.write_path()).parent_path(), fs::path(dir.file("frames")));
  }
  EXPECT_EQ(write_error(dir.file("latest.png"), "new"), "");
  EXPECT_EQ(file_type(dir.file("latest.png")), S_IFLNK);
  EXPECT_EQ(fs::read_symlink(dir.file("latest.png")), fs::path("frames/f.0042.png"));
  EXPECT_EQ(contents(dir.file("frames/f.0042.png")), "new");
  EXPECT_EQ(temp_files_under(dir.path()), std::vector<std::string>{});
}

// a -> sub/b -> ../target.txt: each relative target from its own link's folder.
TEST(OutputTarget, AChainOfLinksIsFollowedToItsEnd) {
  testing::TempDir dir;
  fs::create_directories(dir.file("sub"));
  std::ofstream(dir.file("target.txt")) << "old";
  fs::create_symlink("../target.txt", dir.file("sub/b"));
  fs::create_symlink("sub/b", dir.file("a"));
  EXPECT_EQ(fs::path(classify_output_path(dir.file("a")).final_path).lexically_normal(),
            fs::path(dir.file("target.txt")));
  EXPECT_EQ(write_error(dir.file("a"), "new"), "");
  EXPECT_EQ(contents(dir.file("target.txt")), "new");
  EXPECT_EQ(file_type(dir.file("a")), S_IFLNK);
  EXPECT_EQ(file_type(dir.file("sub/b")), S_IFLNK);
  EXPECT_EQ(temp_files_under(dir.path()), std::vector<std::string>{});
}

TEST(OutputTarget, ALinkToASpecialFileIsThatFile) {
  testing::TempDir dir;
  fs::create_directories(dir.file("frames"));
  fs::create_symlink("frames", dir.file("to-folder"));
  expect_refused(dir, dir.file("to-folder"),
                 "it links to '" + dir.file("frames") + "', a directory", S_IFLNK);
  const std::string fifo = dir.file("pipe");
  testing::FifoReader reader(fifo);
  ASSERT_TRUE(reader.ok());
  fs::create_symlink("pipe", dir.file("to-pipe"));
  EXPECT_EQ(write_error(dir.file("to-pipe"), "through the link"), "");
  EXPECT_EQ(reader.bytes(), "through the link");
  EXPECT_EQ(file_type(dir.file("to-pipe")), S_IFLNK);
  EXPECT_EQ(file_type(fifo), S_IFIFO);
}

// The documented choice: a dangling link's target is created (as the shell's `>` does).
TEST(OutputTarget, ADanglingLinkCreatesItsTargetOrFailsWithoutItsFolder) {
  testing::TempDir dir;
  fs::create_symlink("made.txt", dir.file("link"));
  EXPECT_EQ(write_error(dir.file("link"), "new"), "");
  EXPECT_EQ(file_type(dir.file("link")), S_IFLNK);
  EXPECT_EQ(contents(dir.file("made.txt")), "new");

  fs::create_symlink("missing/made.txt", dir.file("link2"));
  EXPECT_NE(write_error(dir.file("link2"), "new"), "");
  EXPECT_EQ(file_type(dir.file("link2")), S_IFLNK);
  EXPECT_FALSE(fs::exists(dir.file("missing")));
  EXPECT_EQ(temp_files_under(dir.path()), std::vector<std::string>{});
}

TEST(OutputTarget, ALinkLoopIsRefused) {
  testing::TempDir dir;
  fs::create_symlink("b", dir.file("a"));
  fs::create_symlink("a", dir.file("b"));
  const std::string expected = "cannot write '" + dir.file("a") + "': " + std::strerror(ELOOP);
  EXPECT_EQ(classify_output_path(dir.file("a")).problem, expected);
  EXPECT_EQ(write_error(dir.file("a"), "x"), expected);
  EXPECT_EQ(file_type(dir.file("a")), S_IFLNK);
  EXPECT_EQ(temp_files_under(dir.path()), std::vector<std::string>{});
}

// A stream whose reader has gone: EPIPE reported, the process not killed by SIGPIPE.
TEST(OutputTarget, AFifoWhoseReaderLeftFailsWithoutKillingTheProcess) {
  testing::TempDir dir;
  const std::string fifo = dir.file("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0666), 0);
  // Opened here, not blocking, so that a writer that never comes cannot hang the reader.
  const int read_fd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(read_fd, 0);
  std::thread reader([&] {
    pollfd p{read_fd, POLLIN, 0};
    char byte;
    // The first byte (or 10 s), then gone.
    if (::poll(&p, 1, 10000) == 1 && (p.revents & POLLIN)) (void)::read(read_fd, &byte, 1);
    ::close(read_fd);
  });
  const std::string big(1 << 22, 'x');
  const std::string problem = write_error(fifo, big);
  reader.join();
  EXPECT_EQ(problem, "cannot write '" + fifo + "': " + std::strerror(EPIPE));
  EXPECT_EQ(file_type(fifo), S_IFIFO);
}

}  // namespace
}  // namespace morphox
